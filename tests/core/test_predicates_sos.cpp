// Symbolic perturbation of the 3D Delaunay predicates: never zero, equal to
// the exact predicate where that decides, and consistent, i.e. the sign of
// one perturbed 5-point determinant however the points are ordered.
#include "core/exact/predicates.h"
#include "core/exact/predicates_sos.h"
#include "core/tet/delaunay3.h"
#include "core/tet/validate3.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <random>
#include <vector>

namespace vdt {
namespace {

using glm::dvec3;
namespace pred = predicates;

// Points on a small integer grid: four of five are often coplanar and five
// often cospherical, so most calls need the perturbation.
dvec3 gridPoint(std::mt19937_64& rng, int m) {
  std::uniform_int_distribution<int> u(0, m);
  return {u(rng), u(rng), u(rng)};
}

// Five distinct grid points whose first four make a positive tet.
std::array<dvec3, 5> degenerateCase(std::mt19937_64& rng) {
  for (;;) {
    std::array<dvec3, 5> p;
    for (auto& q : p)
      q = gridPoint(rng, 2);
    bool distinct = true;
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < i; ++j)
        distinct = distinct && p[i] != p[j];
    if (!distinct)
      continue;
    const int o = pred::orient3d(p[0], p[1], p[2], p[3]);
    if (o == 0)
      continue;
    if (o < 0)
      std::swap(p[0], p[1]);
    return p;
  }
}

int parity(const std::array<int, 5>& perm) {
  int inversions = 0;
  for (int i = 0; i < 5; ++i)
    for (int j = i + 1; j < 5; ++j)
      inversions += perm[i] > perm[j] ? 1 : 0;
  return inversions % 2 == 0 ? 1 : -1;
}

TEST(PredicatesSoS, NeverZeroAndEqualToInsphereWhenThatDecides) {
  std::mt19937_64 rng(11);
  int ties = 0;
  for (int k = 0; k < 20000; ++k) {
    const auto p = degenerateCase(rng);
    const int exact = pred::insphere(p[0], p[1], p[2], p[3], p[4]);
    const int sos = pred::insphereSoS(p[0], p[1], p[2], p[3], p[4]);
    ASSERT_NE(sos, 0);
    if (exact != 0) {
      ASSERT_EQ(sos, exact);
    } else {
      ++ties;
    }
  }
  EXPECT_GT(ties, 1000); // the cases did exercise the perturbation
}

// The perturbation is that of the lifted points, so the perturbed insphere
// sign is the sign of a 5x5 determinant: alternating in all five points.
// Every ordering whose first four points form a positive tet must therefore
// give parity(ordering) times the same answer. This covers both the 12 even
// reorderings of the tet and odd ones with the tet reoriented, and moving the
// query point into the tet.
TEST(PredicatesSoS, ConsistentUnderAllOrderingsOfTheFivePoints) {
  std::mt19937_64 rng(12);
  for (int k = 0; k < 3000; ++k) {
    const auto p = degenerateCase(rng);
    const int base = pred::insphereSoS(p[0], p[1], p[2], p[3], p[4]);
    std::array<int, 5> perm{0, 1, 2, 3, 4};
    do {
      const dvec3 &a = p[perm[0]], &b = p[perm[1]], &c = p[perm[2]], &d = p[perm[3]], &e = p[perm[4]];
      if (pred::orient3d(a, b, c, d) <= 0)
        continue;
      ASSERT_EQ(parity(perm) * pred::insphereSoS(a, b, c, d, e), base)
          << "case " << k << " ordering " << perm[0] << perm[1] << perm[2] << perm[3] << perm[4];
    } while (std::next_permutation(perm.begin(), perm.end()));
  }
}

TEST(PredicatesSoS, DependsOnCoordinatesNotOnArgumentIdentity) {
  // Same five points at different addresses (copies): same answer.
  std::mt19937_64 rng(13);
  for (int k = 0; k < 1000; ++k) {
    const auto p = degenerateCase(rng);
    const std::array<dvec3, 5> q = p;
    EXPECT_EQ(pred::insphereSoS(p[0], p[1], p[2], p[3], p[4]),
              pred::insphereSoS(q[0], q[1], q[2], q[3], q[4]));
  }
}

TEST(PredicatesSoS, GhostConflictIsOrientationOffThePlane) {
  std::mt19937_64 rng(14);
  for (int k = 0; k < 5000; ++k) {
    const auto p = degenerateCase(rng); // (p0, p1, p2, p3) positive
    // Hull face (p1, p0, p2) seen from outside with inner apex p3.
    const int o = pred::orient3d(p[1], p[0], p[2], p[4]);
    const int g = pred::ghostConflictSoS(p[1], p[0], p[2], p[3], p[4]);
    ASSERT_NE(g, 0);
    if (o != 0) {
      ASSERT_EQ(g, o);
    }
  }
}

TEST(PredicatesSoS, GhostConflictInThePlaneIsTheCircumcircleAndIgnoresTheApex) {
  // A hull face in z = 0; which side is "beyond" follows from orient3d.
  const dvec3 a{1, 0, 0}, b{0, 0, 0}, c{0, 1, 0};
  const dvec3 above{0.2, 0.2, 1}, below{0.2, 0.2, -1};
  const dvec3 outsideSide = pred::orient3d(a, b, c, above) > 0 ? above : below;
  const dvec3 inner = pred::orient3d(a, b, c, above) > 0 ? below : above;
  const dvec3 inner2 = inner + dvec3{3, -2, 0};
  ASSERT_GT(pred::orient3d(a, b, c, outsideSide), 0);
  ASSERT_LT(pred::orient3d(a, b, c, inner2), 0);
  // Strictly inside the circumcircle (centre (0.5, 0.5), radius² 0.5).
  for (const dvec3 q : {dvec3{0.3, 0.3, 0}, dvec3{0.9, 0.9, 0}, dvec3{-0.1, 0.5, 0}}) {
    EXPECT_EQ(pred::ghostConflictSoS(a, b, c, inner, q), 1);
    EXPECT_EQ(pred::ghostConflictSoS(a, b, c, inner2, q), 1);
  }
  // Strictly outside it.
  for (const dvec3 q : {dvec3{2, 2, 0}, dvec3{-0.5, -0.5, 0}, dvec3{1.3, 0.8, 0}}) {
    EXPECT_EQ(pred::ghostConflictSoS(a, b, c, inner, q), -1);
    EXPECT_EQ(pred::ghostConflictSoS(a, b, c, inner2, q), -1);
  }
  // On it: decided by the perturbation, the same for both apexes.
  const dvec3 onCircle{1, 1, 0};
  const int s = pred::ghostConflictSoS(a, b, c, inner, onCircle);
  EXPECT_NE(s, 0);
  EXPECT_EQ(pred::ghostConflictSoS(a, b, c, inner2, onCircle), s);
}

using Tet = std::array<VertexId, 4>;

// The perturbed Delaunay tetrahedralisation is the only one in which no
// point is inside any tet's perturbed circumsphere; check that globally.
void expectGloballyEmptySoS(const TetComplex& m) {
  for (const Tet& t : m.finiteTets())
    for (VertexId v = 0; v < m.vertexCount(); ++v) {
      if (std::find(t.begin(), t.end(), v) != t.end())
        continue;
      EXPECT_LT(pred::insphereSoS(m.point(t[0]), m.point(t[1]), m.point(t[2]), m.point(t[3]), m.point(v)), 0)
          << "vertex " << v << " in the perturbed sphere of (" << t[0] << ", " << t[1] << ", " << t[2] << ", "
          << t[3] << ")";
    }
}

TEST(PredicatesSoS, CubeCornersHaveOnePerturbedDelaunayTetrahedralisation) {
  std::vector<dvec3> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back({i & 1, (i >> 1) & 1, (i >> 2) & 1});
  std::vector<Tet> first;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    auto shuffled = corners;
    std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937_64(seed));
    const auto r = delaunay3(shuffled, Delaunay3Method::Incremental, seed);
    const Validation v = validate3(r.mesh);
    ASSERT_TRUE(v.ok) << (v.problems.empty() ? "" : v.problems.front());
    EXPECT_GT(r.stats.degenerateTies, 0u);
    expectGloballyEmptySoS(r.mesh);
    // Compare as coordinate sets, since the vertex ids follow the shuffle.
    std::vector<std::array<int, 4>> tets;
    for (const Tet& t : r.mesh.finiteTets()) {
      std::array<int, 4> k{};
      for (int i = 0; i < 4; ++i) {
        const dvec3& q = r.mesh.point(t[i]);
        k[i] = static_cast<int>(q.x) + 2 * static_cast<int>(q.y) + 4 * static_cast<int>(q.z);
      }
      std::sort(k.begin(), k.end());
      tets.push_back({k[0], k[1], k[2], k[3]});
    }
    std::sort(tets.begin(), tets.end());
    std::vector<Tet> asIds;
    for (const auto& k : tets)
      asIds.push_back({VertexId(k[0]), VertexId(k[1]), VertexId(k[2]), VertexId(k[3])});
    if (seed == 1) {
      first = asIds;
    } else {
      EXPECT_EQ(asIds, first) << "seed " << seed;
    }
  }
  EXPECT_GE(first.size(), 5u);
  EXPECT_LE(first.size(), 6u);
}

} // namespace
} // namespace vdt
