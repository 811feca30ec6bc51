// Exact orient2d and incircle: the floating-point filter, Shewchuk's stage B
// and the exact stage. The scheme, its constants and their proofs are
// described in predicates_detail.h, the expansion arithmetic in expansion.h.
//
// This file must be compiled with strict IEEE double semantics
// (-fno-fast-math -ffp-contract=off, see CMakeLists.txt).
#include "core/exact/expansion.h"
#include "core/exact/predicates.h"
#include "core/exact/predicates_detail.h"

#include <cmath>
#include <cstddef>

namespace vdt::predicates {
namespace {

// ---------------------------------------------------------------------------
// Exact stages. Kept out of line so that the filters stay small.

[[gnu::noinline]] int orient2d_exact(const glm::dvec2& pa, const glm::dvec2& pb, const glm::dvec2& pc) {
  double p[3][2] = {{pa.x, pa.y}, {pb.x, pb.y}, {pc.x, pc.y}};
  if (!normalize(p, kScaleOrient2d)) {
    return 0;
  }
  const Point2 a{p[0][0], p[0][1]};
  const Point2 b{p[1][0], p[1][1]};
  const Point2 c{p[2][0], p[2][1]};
  return orientFromCrosses(cross(a, b), cross(b, c), cross(a, c)).sign();
}

[[gnu::noinline]] int incircle_exact(const glm::dvec2& pa, const glm::dvec2& pb, const glm::dvec2& pc,
                                     const glm::dvec2& pd) {
  double p[4][2] = {{pa.x, pa.y}, {pb.x, pb.y}, {pc.x, pc.y}, {pd.x, pd.y}};
  if (!normalize(p, kScaleIncircle)) {
    return 0;
  }
  Point2 q[4];
  Expansion<4> lift[4];
  for (std::size_t i = 0; i < 4; ++i) {
    q[i] = Point2{p[i][0], p[i][1]};
    lift[i] = compressed(product(q[i].x, q[i].x) + product(q[i].y, q[i].y));
  }
  const Expansion<4> ab = cross(q[0], q[1]);
  const Expansion<4> ac = cross(q[0], q[2]);
  const Expansion<4> ad = cross(q[0], q[3]);
  const Expansion<4> bc = cross(q[1], q[2]);
  const Expansion<4> bd = cross(q[1], q[3]);
  const Expansion<4> cd = cross(q[2], q[3]);
  // det[[x y x^2+y^2 1]] for rows a, b, c, d, expanded along the lift column:
  //   la O(b,c,d) - lb O(a,c,d) + lc O(a,b,d) - ld O(a,b,c).
  // It equals Shewchuk's incircle determinant on differences to d.
  auto term_a = orientFromCrosses(bc, cd, bd) * lift[0];
  auto term_b = orientFromCrosses(ac, cd, ad) * lift[1];
  auto term_c = orientFromCrosses(ab, bd, ad) * lift[2];
  auto term_d = orientFromCrosses(ab, bc, ac) * lift[3];
  return ((compress(term_a) - compress(term_b)) + (compress(term_c) - compress(term_d))).sign();
}

} // namespace

// ---------------------------------------------------------------------------
// Stage B, falling back to the exact stage (see predicates_detail.h), for
// the calls the inline filters (predicates_filters.h) left undecided.

int detail::orient2dAdapt(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, double permanent) {
  if (stageBApplies(permanent, kMinPermanent2)) {
    const Difference d[4] = {difference(a.x, c.x), difference(b.x, c.x), difference(a.y, c.y),
                             difference(b.y, c.y)};
    const double acx = d[0].value, bcx = d[1].value, acy = d[2].value, bcy = d[3].value;
    const int sign = stageBSign(product(acx, bcy) - product(acy, bcx), d, kOrient2dBoundB * permanent);
    if (sign != 2) {
      return sign;
    }
  }
  return orient2d_exact(a, b, c);
}

int detail::incircleAdapt(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& pd,
                          double permanent) {
  if (stageBApplies(permanent, kMinPermanent4)) {
    const Difference d[6] = {difference(a.x, pd.x), difference(b.x, pd.x), difference(c.x, pd.x),
                             difference(a.y, pd.y), difference(b.y, pd.y), difference(c.y, pd.y)};
    const double adx = d[0].value, bdx = d[1].value, cdx = d[2].value;
    const double ady = d[3].value, bdy = d[4].value, cdy = d[5].value;
    const Expansion<4> alift = compressed(product(adx, adx) + product(ady, ady));
    const Expansion<4> blift = compressed(product(bdx, bdx) + product(bdy, bdy));
    const Expansion<4> clift = compressed(product(cdx, cdx) + product(cdy, cdy));
    const Expansion<4> bc = compressed(product(bdx, cdy) - product(cdx, bdy));
    const Expansion<4> ca = compressed(product(cdx, ady) - product(adx, cdy));
    const Expansion<4> ab = compressed(product(adx, bdy) - product(bdx, ady));
    const int sign = stageBSign((alift * bc + blift * ca) + clift * ab, d, kIncircleBoundB * permanent);
    if (sign != 2) {
      return sign;
    }
  }
  return incircle_exact(a, b, c, pd);
}

} // namespace vdt::predicates
