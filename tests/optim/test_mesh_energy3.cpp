// The parallel 3D mesh energy and gradient (SPEC §1.3): the sum of the tet
// energies, a gradient that matches finite differences of the total and a
// brute-force scatter, results bit-identical for any thread count, and the
// exact orientation check.
#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/tet/tet_complex.h"
#include "kuhn_grid_test_util.h"
#include "optim/energy/mesh_energy3.h"
#include "optim/energy/tet_energy.h"
#include "optim/energy/tet_soup.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace vdt {
namespace {

using V3 = glm::dvec3;
using Tet = std::array<std::uint32_t, 4>;

// The Kuhn grid (kuhn_grid_test_util.h), interior vertices jittered by up to
// `jitter` (small enough to keep every tet positive).
TetComplex kuhnGrid(int n, double jitter, std::uint64_t seed) {
  std::vector<V3> pts = testing::kuhnGridPoints(n);
  testing::jitterInterior(pts, n, jitter, seed);
  return TetComplex::fromTets(std::move(pts),
                              testing::kuhnGridTets(n)); // reorients, checks the mesh is manifold
}

// A jittered Kuhn grid, its soup, and the energy gradient at its points.
struct GridGradient {
  TetComplex complex;
  TetSoup soup;
  std::vector<V3> grad;
  EnergyWorkspace3 ws;
  GridGradient(int n, double jitter, std::uint64_t seed)
      : complex(kuhnGrid(n, jitter, seed)), soup(TetSoup::fromComplex(complex)) {
    MeshEnergy3::energyGradient(soup, complex.points(), ws, grad);
  }
};

TEST(TetSoup, IncidenceListsEveryCornerOnceInOrder) {
  const TetComplex c = kuhnGrid(3, 0.1, 1);
  const TetSoup s = TetSoup::fromComplex(c);
  ASSERT_EQ(s.tets, c.finiteTets());
  ASSERT_EQ(s.numVertices(), c.vertexCount());
  std::vector<int> seen(4 * s.tets.size(), 0);
  for (std::uint32_t v = 0; v < s.numVertices(); ++v)
    for (std::uint32_t i = s.incStart[v]; i < s.incStart[v + 1]; ++i) {
      const std::uint32_t corner = s.incCorner[i];
      EXPECT_EQ(s.tets[corner / 4][corner % 4], v);
      if (i > s.incStart[v]) {
        EXPECT_LT(s.incCorner[i - 1], corner);
      }
      ++seen[corner];
    }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int k) { return k == 1; }));
  EXPECT_THROW(TetSoup::fromTets(3, std::vector<Tet>{{0, 1, 2, 3}}), InputError);
}

// Large enough for the parallel blocks (corner_incidence.h): the rows must
// be the ones a single pass over the tets makes, since the gradient is
// summed in their order.
TEST(TetSoup, IncidenceBuiltInBlocksIsTheOnePassOne) {
  const TetComplex c = kuhnGrid(24, 0.1, 3);
  const TetSoup s = TetSoup::fromComplex(c);
  ASSERT_GT(s.tets.size(), 80000u);
  std::vector<std::vector<std::uint32_t>> rows(s.numVertices());
  for (std::uint32_t e = 0; e < s.tets.size(); ++e)
    for (std::uint32_t k = 0; k < 4; ++k)
      rows[s.tets[e][k]].push_back(4 * e + k);
  ASSERT_EQ(s.incStart.size(), s.numVertices() + 1);
  for (std::uint32_t v = 0; v < s.numVertices(); ++v) {
    const std::vector<std::uint32_t> row(s.incCorner.begin() + s.incStart[v],
                                         s.incCorner.begin() + s.incStart[v + 1]);
    ASSERT_EQ(row, rows[v]) << "vertex " << v;
  }
  TetSoup single;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    single = TetSoup::fromComplex(c);
  }
  EXPECT_EQ(single.incStart, s.incStart);
  EXPECT_EQ(single.incCorner, s.incCorner);
}

TEST(MeshEnergy3, EnergyIsTheSumOfTetEnergies) {
  const TetComplex c = kuhnGrid(4, 0.2, 2);
  const TetSoup s = TetSoup::fromComplex(c);
  EnergyWorkspace3 ws;
  const double e = MeshEnergy3::energy(s, c.points(), ws);
  double plain = 0.0;
  for (const Tet& t : s.tets)
    plain += tetEnergy(c.point(t[0]), c.point(t[1]), c.point(t[2]), c.point(t[3]));
  EXPECT_NEAR(e, plain, 1e-13 * plain);
  EXPECT_GT(e, 0.0);
  EXPECT_LT(e, double(s.tets.size()) * kTetEnergyMax);
  std::vector<V3> grad;
  EXPECT_EQ(MeshEnergy3::energyGradient(s, c.points(), ws, grad), e); // line searches compare the two
}

TEST(MeshEnergy3, SpecTetsAsOneTetMeshes) {
  EnergyWorkspace3 ws;
  std::vector<V3> grad;
  const TetSoup one = TetSoup::fromTets(4, std::vector<Tet>{{0, 1, 2, 3}});
  const std::vector<V3> regular = {V3(1, 1, 1), V3(1, -1, -1), V3(-1, 1, -1), V3(-1, -1, 1)};
  EXPECT_NEAR(MeshEnergy3::energyGradient(one, regular, ws, grad), 0.26889566016931, 1e-13);
  for (const V3& g : grad)
    EXPECT_LT(glm::length(g), 1e-13);
  const std::vector<V3> p = {V3(0, 0, 0), V3(1, 0, 0), V3(0.2, 0.9, 0), V3(0.3, 0.3, 0.8)};
  EXPECT_NEAR(MeshEnergy3::energyGradient(one, p, ws, grad), 0.25735863939329, 1e-13);
  EXPECT_NEAR(grad[0].x, -0.0575999081357, 1e-12);
  EXPECT_NEAR(grad[3].z, 0.0131913062354, 1e-12);
}

TEST(MeshEnergy3, GradientMatchesFiniteDifferencesOfTheTotal) {
  GridGradient g(3, 0.2, 3);
  auto& [c, s, grad, ws] = g;
  std::vector<V3> p = c.points();
  const double h = 1e-5;
  double worst = 0.0;
  for (std::uint32_t v = 0; v < p.size(); ++v)
    for (int a = 0; a < 3; ++a) {
      const double x = p[v][a];
      p[v][a] = x + h;
      const double ep = MeshEnergy3::energy(s, p, ws);
      p[v][a] = x - h;
      const double em = MeshEnergy3::energy(s, p, ws);
      p[v][a] = x;
      worst = std::max(worst, std::abs((ep - em) / (2 * h) - grad[v][a]));
    }
  EXPECT_LT(worst, 1e-8);
}

TEST(MeshEnergy3, GatherEqualsBruteForceScatterAndStarEnergy) {
  GridGradient g(3, 0.25, 4);
  auto& [c, s, grad, ws] = g;
  std::vector<V3> scatter(c.vertexCount(), V3(0.0));
  std::vector<double> star(c.vertexCount(), 0.0);
  for (const Tet& t : s.tets) {
    const TetEnergyGradient eg =
        tetEnergyGradient(c.point(t[0]), c.point(t[1]), c.point(t[2]), c.point(t[3]));
    for (std::size_t k = 0; k < 4; ++k) {
      scatter[t[k]] += eg.grad[k];
      star[t[k]] += eg.energy;
    }
  }
  for (std::uint32_t v = 0; v < c.vertexCount(); ++v) {
    EXPECT_NEAR(glm::length(grad[v] - scatter[v]), 0.0, 1e-14) << v;
    const StarEnergy3 st = vertexStarEnergy3(s, c.points(), v);
    EXPECT_EQ(st.grad, grad[v]) << v; // same order: bit for bit
    EXPECT_NEAR(st.energy, star[v], 1e-14) << v;
  }
}

TEST(MeshEnergy3, VertexInNoTetHasZeroGradient) {
  const TetSoup s = TetSoup::fromTets(5, std::vector<Tet>{{0, 1, 2, 3}});
  const std::vector<V3> p = {V3(0, 0, 0), V3(1, 0, 0), V3(0.2, 0.9, 0), V3(0.3, 0.3, 0.8), V3(5, 5, 5)};
  EnergyWorkspace3 ws;
  std::vector<V3> grad(7, V3(1.0));
  MeshEnergy3::energyGradient(s, p, ws, grad);
  ASSERT_EQ(grad.size(), 5u);
  EXPECT_EQ(grad[4], V3(0.0));
}

TEST(MeshEnergy3, BitIdenticalForAnyThreadCount) {
  const TetComplex c = kuhnGrid(8, 0.25, 5); // 3072 tets: several blocks per thread
  const TetSoup s = TetSoup::fromComplex(c);
  auto run = [&](int threads, std::vector<V3>& grad) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    EnergyWorkspace3 ws;
    const double e = MeshEnergy3::energyGradient(s, c.points(), ws, grad);
    EXPECT_EQ(MeshEnergy3::energy(s, c.points(), ws), e);
    return e;
  };
  std::vector<V3> g1, g2, g4;
  const double e1 = run(1, g1), e2 = run(2, g2), e4 = run(4, g4);
  EXPECT_EQ(e1, e2);
  EXPECT_EQ(e1, e4);
  EXPECT_EQ(g1, g2);
  EXPECT_EQ(g1, g4);
}

TEST(MeshEnergy3, OrientationCheckIsExact) {
  const TetComplex c = kuhnGrid(3, 0.0, 6); // integer coordinates: the midpoint below is exact
  const TetSoup s = TetSoup::fromComplex(c);
  EXPECT_TRUE(MeshEnergy3::allPositive(s, c.points()));
  // Move an interior vertex onto the plane of a face of its star: that tet
  // becomes exactly flat, which counts as not positive.
  std::vector<V3> p = c.points();
  const std::uint32_t v = (1 * 4 + 1) * 4 + 1; // grid vertex (1,1,1)
  ASSERT_FALSE(c.isOnHull(v));
  const std::uint32_t corner = s.incCorner[s.incStart[v]];
  Tet t = s.tets[corner / 4];
  const std::size_t k = corner % 4;
  // The midpoint of an edge of the opposite face lies in the face's plane.
  const V3 a = p[t[(k + 1) % 4]], b = p[t[(k + 2) % 4]];
  p[v] = 0.5 * (a + b);
  ASSERT_EQ(predicates::orient3d(p[t[0]], p[t[1]], p[t[2]], p[t[3]]), 0);
  EXPECT_FALSE(MeshEnergy3::allPositive(s, p));
  // Through the face: inverted.
  p[v] = c.point(v) + 3.0 * (0.5 * (a + b) - c.point(v));
  EXPECT_FALSE(MeshEnergy3::allPositive(s, p));
  const std::atomic<bool> cancel{true};
  EXPECT_FALSE(MeshEnergy3::allPositive(s, c.points(), &cancel));
}

TEST(MeshEnergy3, CancelledEvaluationReturnsPromptly) {
  const TetComplex c = kuhnGrid(6, 0.2, 7);
  const TetSoup s = TetSoup::fromComplex(c);
  const std::atomic<bool> cancel{true};
  EnergyWorkspace3 ws;
  ws.cancel = &cancel;
  std::vector<V3> grad;
  MeshEnergy3::energyGradient(s, c.points(), ws, grad); // value meaningless; must not hang or crash
  EXPECT_EQ(grad.size(), c.vertexCount());
  EXPECT_TRUE(ws.cancelled());
}

} // namespace
} // namespace vdt
