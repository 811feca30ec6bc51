#include "core/tet/quality3.h"

#include "core/exact/predicates.h"
#include "core/tet/tet_numbering.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

// With 6V = |D| and N_i twice the area vector of face i (the face opposite
// vertex i), all four pointing the same way (all inward or all outward),
//   dihedral at edge e = faces i ∩ j:  θ_e = atan2(|D|·l_e, −N_i·N_j)   (SPEC §1.3 times 4·A_i·A_j),
//   inradius  r = 3V/ΣA = |D| / Σ|N_i|,
//   circumradius R = |Σ_{j≠b} l_bj²·N_j| / (2|D|) from any vertex b,
// so 3r/R = 6D² / (Σ|N_i| · |Σ_{j≠b} l_bj²·N_j|). Both atan2 arguments are
// well-conditioned on slivers, where arccos(n_i·n_j) is not; D itself is
// computed from the face and edge with the smallest rounding-error bound.
namespace vdt {

namespace {

using Vec = glm::dvec3;

// Face i's vertices are kFaceVertex[i], whose N_i = (b − a) × (c − a)
// points into the tet when det[p1 − p0, p2 − p0, p3 − p0] > 0 (i.e. for a
// negative tet in TetComplex's convention; the other way round for a
// positive one). Only the consistency of the four matters.
constexpr const auto& kFace = kFaceVertex;

constexpr double kToDeg = 180.0 / std::numbers::pi;

// 2^−⌊log2 m⌋ (exact scaling: every measure here is scale invariant).
double powerOfTwoScale(double m) {
  return std::ldexp(1.0, -std::ilogb(m));
}

// An exactly flat tet counts as the worst shape, 0 and 180 degrees, in the
// extremes and in the histogram: on four coplanar points the formula gives
// each angle exactly 0 or 180 already, but on collinear or coincident ones
// the face normals vanish and atan2(0, -0) makes every angle 180, which would
// leave the tet out of every "min dihedral below" statistic (issue 13).
TetQuality& flatShape(TetQuality& q) {
  const auto& d = q.dihedralDeg;
  if (std::find(d.begin(), d.end(), 0.0) == d.end() || std::find(d.begin(), d.end(), 180.0) == d.end())
    q.dihedralDeg = {0.0, 0.0, 0.0, 180.0, 180.0, 180.0};
  q.minDihedralDeg = 0.0;
  q.maxDihedralDeg = 180.0;
  return q;
}

} // namespace

TetQuality tetQuality(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                      const glm::dvec3& p3) {
  TetQuality q;
  const Vec* p[4] = {&p0, &p1, &p2, &p3};
  Vec e[6];
  double m = 0.0;
  for (int k = 0; k < 6; ++k) {
    e[k] = *p[kEdgeVertex[k][1]] - *p[kEdgeVertex[k][0]];
    m = std::max({m, std::abs(e[k].x), std::abs(e[k].y), std::abs(e[k].z)});
  }
  if (!std::isfinite(m))
    return q; // non-finite input: no shape
  if (!(m > 0.0))
    return flatShape(q); // four coincident points
  const double s = powerOfTwoScale(m);
  double l2[6];
  for (int k = 0; k < 6; ++k) {
    e[k] *= s;
    l2[k] = glm::dot(e[k], e[k]);
  }
  // Scaled edge vector from vertex a to vertex b (a ≠ b), and its squared length.
  auto edge = [&](int a, int b) { return a < b ? e[kEdgeIndex[a][b]] : -e[kEdgeIndex[b][a]]; };
  auto edgeSq = [&](int a, int b) { return l2[kEdgeIndex[a][b]]; };

  Vec N[4];
  double crossBound2[4]; // product of the squared lengths of the two edges crossed for N_i
  for (int i = 0; i < 4; ++i) {
    const int a = kFace[i][0], b = kFace[i][1], c = kFace[i][2];
    const Vec ab = edge(a, b), bc = edge(b, c), ca = edge(c, a);
    const double lab = edgeSq(a, b), lbc = edgeSq(b, c), lca = edgeSq(c, a);
    // Cross the two shorter edges (at the largest angle): least cancellation
    // on needles and caps, where the two long edges are nearly parallel.
    if (lbc >= lab && lbc >= lca) {
      N[i] = glm::cross(ca, ab);
      crossBound2[i] = lca * lab;
    } else if (lca >= lab) {
      N[i] = glm::cross(ab, bc);
      crossBound2[i] = lab * lbc;
    } else {
      N[i] = glm::cross(bc, ca);
      crossBound2[i] = lbc * lca;
    }
  }
  // det = (p_i − p_x)·N_i for any vertex x of face i; its rounding error is
  // about ε·l_ix·√crossBound2[i]. Take the smallest bound.
  double det = 0.0, best = INFINITY;
  for (int i = 0; i < 4; ++i)
    for (int x : kFace[i]) {
      const double bound2 = edgeSq(x, i) * crossBound2[i];
      if (bound2 < best) {
        best = bound2;
        det = glm::dot(edge(x, i), N[i]);
      }
    }
  // 6V in TetComplex's orientation (positive when orient3d > 0, which is
  // det < 0 here), its sign taken from the exact predicate so that
  // volumeLength < 0 only for tets that count as inverted, and a tet that
  // is exactly flat gets exactly 0 and 180 degrees.
  const int o = predicates::orient3d(p0, p1, p2, p3);
  const double D = double(o) * std::abs(det);
  const double absD = std::abs(D);

  double sumSq = 0.0, minSine2 = 1.0;
  q.minDihedralDeg = 180.0;
  q.maxDihedralDeg = 0.0;
  for (int k = 0; k < 6; ++k) {
    sumSq += l2[k];
    const double S = absD * std::sqrt(l2[k]);
    const double C = -glm::dot(N[kEdgeFace[k][0]], N[kEdgeFace[k][1]]);
    const double deg = std::atan2(S, C) * kToDeg;
    q.dihedralDeg[static_cast<std::size_t>(k)] = deg;
    q.minDihedralDeg = std::min(q.minDihedralDeg, deg);
    q.maxDihedralDeg = std::max(q.maxDihedralDeg, deg);
    // The scaled edges are O(1): S² + C² neither overflows nor underflows
    // unless the tet is degenerate, where it is 0.
    const double h2 = S * S + C * C;
    minSine2 = std::min(minSine2, h2 > 0.0 ? S * S / h2 : 0.0);
  }
  if (o == 0)
    flatShape(q);
  q.minSine = std::sqrt(minSine2);
  const double lrms = std::sqrt(sumSq / 6.0);
  q.volumeLength = std::numbers::sqrt2 * D / (lrms * lrms * lrms);

  // Circumcentre from the vertex with the shortest incident edges (the far
  // end of a needle would lose the most to cancellation).
  int base = 0;
  double baseProd = INFINITY;
  for (int b = 0; b < 4; ++b) {
    double prod = 1.0;
    for (int j = 0; j < 4; ++j)
      if (j != b)
        prod *= edgeSq(b, j);
    if (prod < baseProd) {
      baseProd = prod;
      base = b;
    }
  }
  Vec Q(0.0);
  for (int j = 0; j < 4; ++j)
    if (j != base)
      Q += edgeSq(base, j) * N[j];
  const double areaSum = glm::length(N[0]) + glm::length(N[1]) + glm::length(N[2]) + glm::length(N[3]);
  const double denom = areaSum * glm::length(Q);
  q.radiusRatio = denom > 0.0 ? std::min(1.0, 6.0 * D * D / denom) : 0.0;
  return q;
}

std::vector<TetQuality> tetQualities(std::span<const glm::dvec3> points,
                                     std::span<const std::array<std::uint32_t, 4>> tets,
                                     const std::atomic<bool>* cancel) {
  if (cancel && cancel->load(std::memory_order_relaxed))
    return {}; // not even the allocation: tens of megabytes at 10^5 vertices
  std::vector<TetQuality> out(tets.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tets.size(), 1024), [&](const auto& r) {
    if (cancel && cancel->load(std::memory_order_relaxed))
      return;
    for (std::size_t t = r.begin(); t != r.end(); ++t) {
      const auto& v = tets[t];
      out[t] = tetQuality(points[v[0]], points[v[1]], points[v[2]], points[v[3]]);
    }
  });
  return out;
}

} // namespace vdt
