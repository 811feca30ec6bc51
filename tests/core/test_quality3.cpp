// Tet quality measures (SPEC §1.4) against closed forms and against an
// independent long double evaluation: dihedral angles by projecting the two
// opposite vertices onto the plane perpendicular to the edge, the circumcentre
// by Cramer's rule, the inradius from the face areas.
#include "core/exact/predicates.h"
#include "core/tet/quality3.h"
#include "core/tet/tet_numbering.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>

namespace vdt {
namespace {

using V3 = glm::dvec3;
using LD = long double;
struct L3 {
  LD x, y, z;
};
L3 sub(const V3& a, const V3& b) {
  return {LD(a.x) - LD(b.x), LD(a.y) - LD(b.y), LD(a.z) - LD(b.z)};
}
LD dot(const L3& a, const L3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
L3 cross(const L3& a, const L3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
L3 axpy(LD s, const L3& a, const L3& b) { // s·a + b
  return {s * a.x + b.x, s * a.y + b.y, s * a.z + b.z};
}
L3 scaled(LD s, const L3& a) {
  return {s * a.x, s * a.y, s * a.z};
}
LD norm(const L3& a) {
  return std::sqrt(dot(a, a));
}

constexpr LD kDeg = 180.0L / std::numbers::pi_v<LD>;

struct Reference {
  std::array<LD, 6> dihedralDeg;
  LD minSine, volumeLength, radiusRatio;
};

// Independent of quality3.cpp's formulas.
Reference reference(const std::array<V3, 4>& p) {
  Reference r{};
  r.minSine = 1;
  for (int k = 0; k < 6; ++k) {
    const int a = kEdgeVertex[k][0], b = kEdgeVertex[k][1];
    int others[2], n = 0;
    for (int i = 0; i < 4; ++i)
      if (i != a && i != b)
        others[n++] = i;
    const L3 e = sub(p[b], p[a]);
    const LD ee = dot(e, e);
    auto perp = [&](int i) {
      const L3 u = sub(p[i], p[a]);
      return axpy(-dot(u, e) / ee, e, u);
    };
    const L3 u = perp(others[0]), v = perp(others[1]);
    const LD theta = std::atan2(norm(cross(u, v)), dot(u, v));
    r.dihedralDeg[std::size_t(k)] = theta * kDeg;
    r.minSine = std::min(r.minSine, std::sin(theta));
  }
  // Signed volume in TetComplex's orientation (orient3d > 0 positive).
  const L3 a = sub(p[0], p[3]), b = sub(p[1], p[3]), c = sub(p[2], p[3]);
  const LD sixV = dot(a, cross(b, c));
  LD sumSq = 0;
  for (const auto& e : kEdgeVertex) {
    const L3 d = sub(p[e[1]], p[e[0]]);
    sumSq += dot(d, d);
  }
  const LD lrms = std::sqrt(sumSq / 6);
  r.volumeLength = std::sqrt(2.0L) * sixV / (lrms * lrms * lrms);
  // Circumcentre x − p0 solves 2·(p_i − p0)·x = |p_i − p0|², i = 1..3.
  const L3 u = sub(p[1], p[0]), v = sub(p[2], p[0]), w = sub(p[3], p[0]);
  const LD det = dot(u, cross(v, w));
  const L3 num = axpy(dot(u, u), cross(v, w), axpy(dot(v, v), cross(w, u), scaled(dot(w, w), cross(u, v))));
  const LD R = norm(num) / std::abs(2 * det);
  LD area = 0;
  for (int i = 0; i < 4; ++i) {
    int f[3], n = 0;
    for (int j = 0; j < 4; ++j)
      if (j != i)
        f[n++] = j;
    area += norm(cross(sub(p[f[1]], p[f[0]]), sub(p[f[2]], p[f[0]]))) / 2;
  }
  const LD inr = std::abs(sixV) / 2 / area; // 3V / ΣA
  r.radiusRatio = 3 * inr / R;
  return r;
}

TetQuality quality(const std::array<V3, 4>& p) {
  return tetQuality(p[0], p[1], p[2], p[3]);
}

void expectMatchesReference(const std::array<V3, 4>& p, double angleTol, double relTol) {
  const TetQuality q = quality(p);
  const Reference r = reference(p);
  double lo = 180, hi = 0;
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_NEAR(q.dihedralDeg[k], double(r.dihedralDeg[k]), angleTol) << "edge " << k;
    lo = std::min(lo, q.dihedralDeg[k]);
    hi = std::max(hi, q.dihedralDeg[k]);
  }
  EXPECT_EQ(q.minDihedralDeg, lo);
  EXPECT_EQ(q.maxDihedralDeg, hi);
  EXPECT_NEAR(q.minSine, double(r.minSine), relTol * double(r.minSine) + 1e-15);
  EXPECT_NEAR(q.volumeLength, double(r.volumeLength), relTol * std::abs(double(r.volumeLength)));
  EXPECT_NEAR(q.radiusRatio, double(r.radiusRatio), relTol * double(r.radiusRatio));
}

const std::array<V3, 4> kRegular = {V3(1, 1, 1), V3(1, -1, -1), V3(-1, 1, -1), V3(-1, -1, 1)};

TEST(TetQuality, RegularTetIsPerfect) {
  ASSERT_GT(predicates::orient3d(kRegular[0], kRegular[1], kRegular[2], kRegular[3]), 0);
  const TetQuality q = quality(kRegular);
  EXPECT_NEAR(kRegularTetDihedralDeg, std::acos(1.0 / 3.0) * 180.0 / std::numbers::pi, 1e-13);
  for (double d : q.dihedralDeg)
    EXPECT_NEAR(d, kRegularTetDihedralDeg, 1e-12);
  EXPECT_NEAR(q.minSine, 2.0 * std::numbers::sqrt2 / 3.0, 1e-15);
  EXPECT_NEAR(q.volumeLength, 1.0, 1e-15);
  EXPECT_NEAR(q.radiusRatio, 1.0, 1e-15);
}

TEST(TetQuality, CornerTetClosedForms) {
  // (0,0,0),(1,0,0),(0,1,0),(0,0,1): right angles at the three axis edges,
  // arccos(1/√3) at the others; V = 1/6, r = 3V/ΣA, R = √3/2.
  const std::array<V3, 4> p = {V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0), V3(0, 0, 1)};
  const TetQuality q = quality(p);
  const double other = std::acos(1.0 / std::sqrt(3.0)) * 180.0 / std::numbers::pi;
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_NEAR(q.dihedralDeg[k], 90.0, 1e-12);
  for (std::size_t k = 3; k < 6; ++k)
    EXPECT_NEAR(q.dihedralDeg[k], other, 1e-12);
  EXPECT_NEAR(q.minSine, std::sqrt(2.0 / 3.0), 1e-15);
  const double lrms = std::sqrt(1.5);
  // orient3d of this order is negative: the signed measure says so.
  ASSERT_LT(predicates::orient3d(p[0], p[1], p[2], p[3]), 0);
  EXPECT_NEAR(q.volumeLength, -std::numbers::sqrt2 / (lrms * lrms * lrms), 1e-15);
  const double r = 0.5 / (1.5 + std::sqrt(3.0) / 2.0), R = std::sqrt(3.0) / 2.0;
  EXPECT_NEAR(q.radiusRatio, 3.0 * r / R, 1e-15);
}

TEST(TetQuality, RandomTetsMatchIndependentReference) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 200; ++k) {
    std::array<V3, 4> p;
    for (auto& x : p)
      x = V3(u(rng), u(rng), u(rng));
    SCOPED_TRACE(k);
    expectMatchesReference(p, 1e-9, 1e-9);
  }
}

TEST(TetQuality, SliverIsAccurateAndFinite) {
  // The two diagonals of the unit square, one lifted by h: dihedral angles at
  // the diagonals are 180° − 2·atan(√2·h), the other four are near 0.
  for (double h : {1e-3, 1e-6, 1e-9, 1e-12}) {
    SCOPED_TRACE(h);
    const std::array<V3, 4> p = {V3(0, 0, 0), V3(1, 1, 0), V3(1, 0, h), V3(0, 1, h)};
    const TetQuality q = quality(p);
    const double diag = 180.0 - 2.0 * std::atan(std::numbers::sqrt2 * h) * 180.0 / std::numbers::pi;
    EXPECT_NEAR(q.dihedralDeg[0], diag, 1e-12); // edge 01
    EXPECT_NEAR(q.dihedralDeg[5], diag, 1e-12); // edge 23
    for (std::size_t k = 1; k < 5; ++k) {
      EXPECT_GT(q.dihedralDeg[k], 0.0);
      EXPECT_LT(q.dihedralDeg[k], 200.0 * h);
    }
    // Relative accuracy of the small measures, well beyond what arccos gives.
    expectMatchesReference(p, 1e-10, 1e-6);
    // |det| = 2h, Σl² = 8 + 4h²: 6√2·V/l_rms³ with V = h/3.
    const double lrms = std::sqrt((8.0 + 4.0 * h * h) / 6.0);
    const int o = predicates::orient3d(p[0], p[1], p[2], p[3]);
    ASSERT_NE(o, 0);
    EXPECT_NEAR(q.volumeLength, o * 2.0 * std::numbers::sqrt2 * h / (lrms * lrms * lrms), 1e-9 * h);
    EXPECT_GT(q.radiusRatio, 0.0);
    EXPECT_LT(q.radiusRatio, 10.0 * h);
    EXPECT_GT(q.minSine, 0.0);
    EXPECT_LT(q.minSine, 10.0 * h);
  }
}

TEST(TetQuality, RotatedSliversMatchReference) {
  // Rounded coordinates: the relative error of the small measures grows like
  // 1e-16 / (relative thickness), not like the 1e-8 / √thickness of arccos.
  std::mt19937_64 rng(9);
  std::normal_distribution<double> g;
  for (double h : {1e-3, 1e-6}) {
    for (int k = 0; k < 20; ++k) {
      SCOPED_TRACE(k);
      double w = g(rng), x = g(rng), y = g(rng), z = g(rng);
      const double n = std::sqrt(w * w + x * x + y * y + z * z);
      w /= n, x /= n, y /= n, z /= n;
      const glm::dmat3 rot(1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y),
                           2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x),
                           2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y));
      const std::array<V3, 4> p = {rot * V3(0, 0, 0), rot * V3(1, 1, 0), rot * V3(1, 0, h),
                                   rot * V3(0, 1, h)};
      expectMatchesReference(p, 1e-10, 1e-13 / h);
    }
  }
}

TEST(TetQuality, ExactlyFlatTetGivesLimits) {
  const std::array<V3, 4> p = {V3(0, 0, 0), V3(1, 1, 0), V3(1, 0, 0), V3(0, 1, 0)};
  ASSERT_EQ(predicates::orient3d(p[0], p[1], p[2], p[3]), 0);
  const TetQuality q = quality(p);
  EXPECT_EQ(q.minDihedralDeg, 0.0);
  EXPECT_EQ(q.maxDihedralDeg, 180.0);
  EXPECT_EQ(q.dihedralDeg[0], 180.0);
  EXPECT_EQ(q.dihedralDeg[5], 180.0);
  EXPECT_EQ(q.minSine, 0.0);
  EXPECT_EQ(q.volumeLength, 0.0);
  EXPECT_EQ(q.radiusRatio, 0.0);
  // Coincident points and a needle of three coincident points: no NaN.
  for (const auto& d :
       {std::array<V3, 4>{V3(1), V3(1), V3(1), V3(1)}, std::array<V3, 4>{V3(0), V3(0), V3(0), V3(1, 2, 3)}}) {
    const TetQuality z = quality(d);
    for (double a : z.dihedralDeg)
      EXPECT_FALSE(std::isnan(a));
    EXPECT_FALSE(std::isnan(z.volumeLength));
    EXPECT_FALSE(std::isnan(z.radiusRatio));
    EXPECT_EQ(z.volumeLength, 0.0);
    EXPECT_EQ(z.radiusRatio, 0.0);
  }
}

TEST(TetQuality, CollinearAndCoincidentTetsCountAsFlatNotAsPerfect) {
  // Issue 13: four collinear vertices have zero face normals, and every angle
  // came out atan2(0, -0) = 180 degrees, so the tet was in no "min dihedral
  // below 10 degrees" count. Coincident ones gave 0 and 0.
  for (const auto& d :
       {std::array<V3, 4>{V3(0, 0, 0), V3(1, 0, 0), V3(2, 0, 0), V3(3, 0, 0)},
        std::array<V3, 4>{V3(0), V3(0), V3(0), V3(1, 2, 3)}, std::array<V3, 4>{V3(1), V3(1), V3(1), V3(1)}}) {
    const TetQuality z = quality(d);
    EXPECT_EQ(z.minDihedralDeg, 0.0);
    EXPECT_EQ(z.maxDihedralDeg, 180.0);
    EXPECT_EQ(*std::min_element(z.dihedralDeg.begin(), z.dihedralDeg.end()), 0.0);
    EXPECT_EQ(*std::max_element(z.dihedralDeg.begin(), z.dihedralDeg.end()), 180.0);
  }
}

TEST(TetQuality, InvertedTetIsTheMirrorImageWithNegativeVolume) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 50; ++k) {
    std::array<V3, 4> p;
    for (auto& x : p)
      x = V3(u(rng), u(rng), u(rng));
    if (predicates::orient3d(p[0], p[1], p[2], p[3]) < 0)
      std::swap(p[2], p[3]);
    const TetQuality a = quality(p);
    std::array<V3, 4> s = {p[1], p[0], p[2], p[3]};
    const TetQuality b = quality(s);
    EXPECT_GT(a.volumeLength, 0.0);
    EXPECT_NEAR(b.volumeLength, -a.volumeLength, 1e-14);
    EXPECT_NEAR(b.radiusRatio, a.radiusRatio, 1e-14);
    EXPECT_NEAR(b.minSine, a.minSine, 1e-14);
    EXPECT_NEAR(b.minDihedralDeg, a.minDihedralDeg, 1e-12);
    EXPECT_NEAR(b.maxDihedralDeg, a.maxDihedralDeg, 1e-12);
    // Edge 01 is edge 01 again; 02 ↔ 12 and 03 ↔ 13 swap.
    EXPECT_NEAR(b.dihedralDeg[1], a.dihedralDeg[3], 1e-12);
    EXPECT_NEAR(b.dihedralDeg[4], a.dihedralDeg[2], 1e-12);
  }
}

TEST(TetQuality, InvariantUnderSimilarities) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> g;
  for (int k = 0; k < 50; ++k) {
    std::array<V3, 4> p;
    for (auto& x : p)
      x = V3(u(rng), u(rng), u(rng));
    const TetQuality a = quality(p);
    // Rotation (unit quaternion), scale, translation: equal to rounding.
    double w = g(rng), x = g(rng), y = g(rng), z = g(rng);
    const double n = std::sqrt(w * w + x * x + y * y + z * z);
    w /= n, x /= n, y /= n, z /= n;
    const glm::dmat3 rot(1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y),
                         2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x),
                         2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y));
    const double scale = std::exp(4.0 * u(rng));
    const V3 shift(u(rng), u(rng), u(rng));
    std::array<V3, 4> t;
    for (std::size_t i = 0; i < 4; ++i)
      t[i] = scale * (rot * p[i]) + shift;
    const TetQuality b = quality(t);
    for (std::size_t e = 0; e < 6; ++e)
      EXPECT_NEAR(b.dihedralDeg[e], a.dihedralDeg[e], 1e-9);
    EXPECT_NEAR(b.minSine, a.minSine, 1e-10);
    EXPECT_NEAR(b.volumeLength, a.volumeLength, 1e-10);
    EXPECT_NEAR(b.radiusRatio, a.radiusRatio, 1e-10);
    // Power-of-two scales far from 1: bit-identical (no overflow, no underflow).
    for (int e : {-500, 500}) {
      std::array<V3, 4> s;
      for (std::size_t i = 0; i < 4; ++i)
        s[i] = std::ldexp(1.0, e) * p[i];
      const TetQuality c = quality(s);
      EXPECT_EQ(c.dihedralDeg, a.dihedralDeg);
      EXPECT_EQ(c.volumeLength, a.volumeLength);
      EXPECT_EQ(c.radiusRatio, a.radiusRatio);
    }
  }
}

TEST(TetQuality, PerMeshArraysEqualPerTetValues) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<V3> pts(300);
  for (auto& x : pts)
    x = V3(u(rng), u(rng), u(rng));
  std::vector<std::array<std::uint32_t, 4>> tets(5000);
  std::uniform_int_distribution<std::uint32_t> pick(0, 299);
  for (auto& t : tets)
    t = {pick(rng), pick(rng), pick(rng), pick(rng)};
  const std::vector<TetQuality> all = tetQualities(pts, tets);
  ASSERT_EQ(all.size(), tets.size());
  for (std::size_t k = 0; k < tets.size(); ++k) {
    const auto& t = tets[k];
    const TetQuality q = tetQuality(pts[t[0]], pts[t[1]], pts[t[2]], pts[t[3]]);
    ASSERT_EQ(all[k].dihedralDeg, q.dihedralDeg) << k;
    ASSERT_EQ(all[k].volumeLength, q.volumeLength) << k;
    ASSERT_EQ(all[k].radiusRatio, q.radiusRatio) << k;
  }
}

} // namespace
} // namespace vdt
