// EnergyGradientCache (energy_cache.h): after moves, flips and a complex
// restored from a copy, E and ∇E equal a full MeshEnergy pass bit for bit,
// and only the elements that changed are computed again.
#include "../core/tet_test_util.h"
#include "core/tet/delaunay3.h"
#include "core/tet/tet_flips.h"
#include "core/tri/constraints2.h"
#include "core/tri/delaunay2.h"
#include "core/tri/flips2.h"
#include "optim/energy/mesh_energy2.h"
#include "optim/energy/mesh_energy3.h"
#include "optim/energy/tet_soup.h"
#include "optim/energy/triangle_soup.h"

#include "core/exact/predicates.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace vdt {
namespace {

template <class Vec> void expectSameBits(const std::vector<Vec>& a, const std::vector<Vec>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t v = 0; v < a.size(); ++v)
    for (int k = 0; k < Vec::length(); ++k)
      ASSERT_EQ(a[v][k], b[v][k]) << "vertex " << v << " component " << k;
}

// The cache's E and ∇E against a full pass over the same soup and positions.
template <class Cache, class Energy, class Soup, class Vec>
std::size_t checkAgainstFullPass(Cache& cache, const Soup& soup, const std::vector<Vec>& pos) {
  std::vector<Vec> cached, full;
  typename Energy::Workspace ws;
  const double e = cache.energyGradient(soup, pos, cached);
  const double f = Energy::energyGradient(soup, pos, ws, full);
  EXPECT_EQ(e, f);
  expectSameBits(cached, full);
  return cache.recomputed();
}

std::vector<glm::dvec2> randomPoints2(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<glm::dvec2> p(n);
  for (auto& q : p)
    q = {u(rng), u(rng)};
  return p;
}

TEST(EnergyCache2, EqualsAFullPassAfterMovesAndFlips) {
  Mesh2 mesh = delaunay2(randomPoints2(2000, 3)).mesh;
  TriangleSoup soup = TriangleSoup::fromMesh(mesh);
  EnergyCache2 cache;
  const std::size_t all = checkAgainstFullPass<EnergyCache2, MeshEnergy2>(cache, soup, soup.pos);
  EXPECT_EQ(all, soup.tris.size()); // the first call computes everything
  EXPECT_EQ((checkAgainstFullPass<EnergyCache2, MeshEnergy2>(cache, soup, soup.pos)), 0u);

  // Move interior vertices by a fraction of the spacing and repair: the
  // elements around the moved vertices and the flipped ones change.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.006, 0.006);
  for (int round = 0; round < 5; ++round) {
    for (int i = 0; i < 40; ++i) {
      const auto v = Mesh2::VertexHandle(static_cast<int>(rng() % mesh.n_vertices()));
      if (isFixedVertex(mesh, v))
        continue;
      const auto p = mesh.point(v);
      const Mesh2::Point q{p[0] + u(rng), p[1] + u(rng), 0.0};
      bool positive = true; // keep every triangle positive, as the optimiser does
      for (auto f : mesh.vf_range(v)) {
        glm::dvec2 c[3];
        int k = 0;
        for (auto w : mesh.fv_range(f))
          c[k++] = w == v ? glm::dvec2(q[0], q[1]) : pos2(mesh, w);
        positive = positive && predicates::orient2d(c[0], c[1], c[2]) > 0;
      }
      if (positive)
        mesh.set_point(v, q);
    }
    const Repair2Stats flips = lawsonRepair2(mesh, illegalEdges(mesh));
    soup = TriangleSoup::fromMesh(mesh);
    const std::size_t changed = checkAgainstFullPass<EnergyCache2, MeshEnergy2>(cache, soup, soup.pos);
    EXPECT_GT(changed, 0u);
    EXPECT_LT(changed, soup.tris.size() / 4) << "round " << round << ", " << flips.flips << " flips";
  }
  // Every vertex moved: a full pass, still the same values.
  for (auto& p : soup.pos)
    p *= 1.0 + 1e-9;
  EXPECT_EQ((checkAgainstFullPass<EnergyCache2, MeshEnergy2>(cache, soup, soup.pos)), soup.tris.size());
}

// The same positions with other connectivity: a flip alone, no vertex
// moved. The cache must see the rebuilt soup (its connectivity stamp) and not
// hand back its last result, and a copy of a soup is the same soup to it.
TEST(EnergyCache2, SeesAFlipAtUnchangedPositions) {
  Mesh2 mesh = delaunay2(randomPoints2(500, 11)).mesh;
  TriangleSoup soup = TriangleSoup::fromMesh(mesh);
  EnergyCache2 cache;
  checkAgainstFullPass<EnergyCache2, MeshEnergy2>(cache, soup, soup.pos);
  const TriangleSoup copy = soup;
  EXPECT_EQ((checkAgainstFullPass<EnergyCache2, MeshEnergy2>(cache, copy, copy.pos)), 0u);

  // Flip one interior edge whose quadrilateral is strictly convex (the mesh
  // is no longer Delaunay there, which the energy does not mind).
  bool flipped = false;
  for (auto e : mesh.edges())
    if (!mesh.is_boundary(e) && isFlipConvex(mesh, e)) {
      flipEdge(mesh, e);
      flipped = true;
      break;
    }
  ASSERT_TRUE(flipped);
  const std::uint64_t before = soup.connectivityStamp;
  soup.updateConnectivity(mesh);
  EXPECT_NE(soup.connectivityStamp, before);
  EXPECT_EQ((checkAgainstFullPass<EnergyCache2, MeshEnergy2>(cache, soup, soup.pos)), 2u);
}

TEST(EnergyCache3, EqualsAFullPassAfterMovesFlipsAndARestoredCopy) {
  TetComplex complex = delaunay3(testing::randomPoints(1500, 7)).mesh;
  TetSoup soup = TetSoup::fromComplex(complex);
  EnergyCache3 cache;
  EXPECT_EQ((checkAgainstFullPass<EnergyCache3, MeshEnergy3>(cache, soup, complex.points())),
            soup.tets.size());
  EXPECT_EQ((checkAgainstFullPass<EnergyCache3, MeshEnergy3>(cache, soup, complex.points())), 0u);

  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  const TetComplex before = complex;
  for (int round = 0; round < 4; ++round) {
    for (int i = 0; i < 30; ++i) {
      const VertexId v = static_cast<VertexId>(rng() % complex.vertexCount());
      if (complex.isFixed(v))
        continue;
      const glm::dvec3 old = complex.points()[v];
      complex.setPoint(v, old + glm::dvec3(u(rng), u(rng), u(rng)));
      if (!MeshEnergy3::allPositive(soup, complex.points())) // as the optimiser keeps them
        complex.setPoint(v, old);
    }
    const Repair3Stats flips = lawsonRepair3(complex);
    soup.updateConnectivity(complex);
    const std::size_t changed =
        checkAgainstFullPass<EnergyCache3, MeshEnergy3>(cache, soup, complex.points());
    EXPECT_GT(changed, 0u);
    EXPECT_LT(changed, soup.tets.size() / 4)
        << "round " << round << ", " << flips.flips23 + flips.flips32 + flips.flips44 << " flips";
  }
  // The complex before the moves, restored from its copy (its slots hold
  // other tets than the cache's): the same values as a full pass.
  complex = before;
  soup.updateConnectivity(complex);
  checkAgainstFullPass<EnergyCache3, MeshEnergy3>(cache, soup, complex.points());
}

} // namespace
} // namespace vdt
