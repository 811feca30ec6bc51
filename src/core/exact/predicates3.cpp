// Exact orient3d and insphere: the floating-point filter, Shewchuk's stage B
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

// det[[x y z 1]] for rows i < j < k < l of the (scaled) points, which is
// Shewchuk's orient3d(p_i, p_j, p_k, p_l), expanded along the z column:
//   z_i O(j,k,l) - z_j O(i,k,l) + z_k O(i,j,l) - z_l O(i,j,k),
// from the 2D orientations O of the xy-projections.
inline Expansion<96> orient3d_from_orients(const Point3& pi, const Point3& pj, const Point3& pk,
                                           const Point3& pl, const Expansion<12>& jkl,
                                           const Expansion<12>& ikl, const Expansion<12>& ijl,
                                           const Expansion<12>& ijk) {
  return compressed(((jkl * pi.z) - (ikl * pj.z)) + ((ijl * pk.z) - (ijk * pl.z)));
}

[[gnu::noinline]] int orient3d_exact(const glm::dvec3& pa, const glm::dvec3& pb, const glm::dvec3& pc,
                                     const glm::dvec3& pd) {
  double p[4][3] = {{pa.x, pa.y, pa.z}, {pb.x, pb.y, pb.z}, {pc.x, pc.y, pc.z}, {pd.x, pd.y, pd.z}};
  if (!normalize(p, kScaleOrient3d)) {
    return 0;
  }
  Point3 q[4];
  for (std::size_t i = 0; i < 4; ++i) {
    q[i] = Point3{p[i][0], p[i][1], p[i][2]};
  }
  const Expansion<4> ab = cross(q[0], q[1]);
  const Expansion<4> ac = cross(q[0], q[2]);
  const Expansion<4> ad = cross(q[0], q[3]);
  const Expansion<4> bc = cross(q[1], q[2]);
  const Expansion<4> bd = cross(q[1], q[3]);
  const Expansion<4> cd = cross(q[2], q[3]);
  return orient3d_from_orients(q[0], q[1], q[2], q[3], orientFromCrosses(bc, cd, bd),
                               orientFromCrosses(ac, cd, ad), orientFromCrosses(ab, bd, ad),
                               orientFromCrosses(ab, bc, ac))
      .sign();
}

[[gnu::noinline]] int insphere_exact(const glm::dvec3& pa, const glm::dvec3& pb, const glm::dvec3& pc,
                                     const glm::dvec3& pd, const glm::dvec3& pe) {
  constexpr std::size_t kPoints = 5;
  double p[kPoints][3] = {
      {pa.x, pa.y, pa.z}, {pb.x, pb.y, pb.z}, {pc.x, pc.y, pc.z}, {pd.x, pd.y, pd.z}, {pe.x, pe.y, pe.z}};
  if (!normalize(p, kScaleInsphere)) {
    return 0;
  }
  Point3 q[kPoints];
  for (std::size_t i = 0; i < kPoints; ++i) {
    q[i] = Point3{p[i][0], p[i][1], p[i][2]};
  }
  // All pairwise crosses and all 2D orientations of point triples.
  Expansion<4> crosses[kPoints][kPoints];
  for (std::size_t i = 0; i < kPoints; ++i) {
    for (std::size_t j = i + 1; j < kPoints; ++j) {
      crosses[i][j] = compressed(cross(q[i], q[j]));
    }
  }
  // orients[mask]: O(i, j, k) for i < j < k, mask = 2^i + 2^j + 2^k.
  const auto mask = [](std::size_t i, std::size_t j, std::size_t k) {
    return (std::size_t{1} << i) | (std::size_t{1} << j) | (std::size_t{1} << k);
  };
  Expansion<12> orients[1 << kPoints];
  for (std::size_t i = 0; i < kPoints; ++i) {
    for (std::size_t j = i + 1; j < kPoints; ++j) {
      for (std::size_t k = j + 1; k < kPoints; ++k) {
        orients[mask(i, j, k)] = orientFromCrosses(crosses[i][j], crosses[j][k], crosses[i][k]);
      }
    }
  }
  // det[[x y z x^2+y^2+z^2 1]] for rows a..e, expanded along the lift column:
  //   sum_r (-1)^(r+1) lift_r orient3d(the other four, in order), r = 0..4.
  // It equals Shewchuk's insphere determinant on differences to e.
  Expansion<5 * 1152> det;
  for (std::size_t r = 0; r < kPoints; ++r) {
    std::size_t rest[4];
    std::size_t m = 0;
    for (std::size_t i = 0; i < kPoints; ++i) {
      if (i != r) {
        rest[m++] = i;
      }
    }
    const auto [i, j, k, l] = rest;
    const Expansion<96> orient =
        orient3d_from_orients(q[i], q[j], q[k], q[l], orients[mask(j, k, l)], orients[mask(i, k, l)],
                              orients[mask(i, j, l)], orients[mask(i, j, k)]);
    const Expansion<6> lift =
        compressed((product(q[r].x, q[r].x) + product(q[r].y, q[r].y)) + product(q[r].z, q[r].z));
    Expansion<1152> term = orient * lift;
    compress(term);
    if (r % 2 == 1) {
      accumulate<false>(det, term);
    } else {
      accumulate<true>(det, term);
    }
    compress(det);
  }
  return det.sign();
}

} // namespace

// ---------------------------------------------------------------------------
// Stage B, falling back to the exact stage (see predicates_detail.h), for
// the calls the inline filters (predicates_filters.h) left undecided.

int detail::orient3dAdapt(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& pd,
                          double permanent) {
  if (stageBApplies(permanent, kMinPermanent3)) {
    const Difference d[9] = {difference(a.x, pd.x), difference(b.x, pd.x), difference(c.x, pd.x),
                             difference(a.y, pd.y), difference(b.y, pd.y), difference(c.y, pd.y),
                             difference(a.z, pd.z), difference(b.z, pd.z), difference(c.z, pd.z)};
    const double adx = d[0].value, bdx = d[1].value, cdx = d[2].value;
    const double ady = d[3].value, bdy = d[4].value, cdy = d[5].value;
    const double adz = d[6].value, bdz = d[7].value, cdz = d[8].value;
    const Expansion<4> bc = compressed(product(bdx, cdy) - product(cdx, bdy));
    const Expansion<4> ca = compressed(product(cdx, ady) - product(adx, cdy));
    const Expansion<4> ab = compressed(product(adx, bdy) - product(bdx, ady));
    const int sign = stageBSign((bc * adz + ca * bdz) + ab * cdz, d, kOrient3dBoundB * permanent);
    if (sign != 2) {
      return sign;
    }
  }
  return orient3d_exact(a, b, c, pd);
}

int detail::insphereAdapt(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& pd,
                          const glm::dvec3& e, double permanent) {
  if (stageBApplies(permanent, kMinPermanent5)) {
    const Difference d[12] = {difference(a.x, e.x),  difference(b.x, e.x),  difference(c.x, e.x),
                              difference(pd.x, e.x), difference(a.y, e.y),  difference(b.y, e.y),
                              difference(c.y, e.y),  difference(pd.y, e.y), difference(a.z, e.z),
                              difference(b.z, e.z),  difference(c.z, e.z),  difference(pd.z, e.z)};
    // Rows p = a, b, c, d of differences to e.
    Point3 p[4];
    for (std::size_t i = 0; i < 4; ++i) {
      p[i] = Point3{d[i].value, d[4 + i].value, d[8 + i].value};
    }
    const Expansion<4> ab = compressed(cross(p[0], p[1]));
    const Expansion<4> bc = compressed(cross(p[1], p[2]));
    const Expansion<4> cd = compressed(cross(p[2], p[3]));
    const Expansion<4> da = compressed(cross(p[3], p[0]));
    const Expansion<4> ac = compressed(cross(p[0], p[2]));
    const Expansion<4> bd = compressed(cross(p[1], p[3]));
    // 3x3 minors det[p; q; r] expanded along z, then the lift column.
    const Expansion<24> abc = compressed((bc * p[0].z - ac * p[1].z) + ab * p[2].z);
    const Expansion<24> bcd = compressed((cd * p[1].z - bd * p[2].z) + bc * p[3].z);
    const Expansion<24> cda = compressed((da * p[2].z + ac * p[3].z) + cd * p[0].z);
    const Expansion<24> dab = compressed((ab * p[3].z + bd * p[0].z) + da * p[1].z);
    Expansion<6> lift[4];
    for (std::size_t i = 0; i < 4; ++i) {
      lift[i] = compressed((product(p[i].x, p[i].x) + product(p[i].y, p[i].y)) + product(p[i].z, p[i].z));
    }
    const int sign = stageBSign((abc * lift[3] - dab * lift[2]) + (cda * lift[1] - bcd * lift[0]), d,
                                kInsphereBoundB * permanent);
    if (sign != 2) {
      return sign;
    }
  }
  return insphere_exact(a, b, c, pd, e);
}

} // namespace vdt::predicates
