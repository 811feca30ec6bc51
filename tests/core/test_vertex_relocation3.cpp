// Vertex removal and relocation in a Delaunay tetrahedral complex: the result
// is exactly the Delaunay tetrahedralisation of the new point set (unique
// under the perturbation, so it is compared tet by tet with a rebuild), and
// refused operations leave the complex untouched.
#include "core/tet/delaunay3.h"
#include "core/tet/validate3.h"
#include "core/tet/vertex_relocation3.h"
#include "tet_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <set>

namespace vdt {
namespace {

using namespace vdt::testing; // tet_test_util.h

// The unit cube's corners, then random points inside: the hull is the cube.
std::vector<glm::dvec3> cubeWithInterior(std::size_t n, std::uint64_t seed) {
  std::vector<glm::dvec3> p;
  for (int i = 0; i < 8; ++i)
    p.push_back({i & 1, (i >> 1) & 1, (i >> 2) & 1});
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.05, 0.95);
  for (std::size_t k = 0; k < n; ++k)
    p.push_back({u(rng), u(rng), u(rng)});
  return p;
}

// The Delaunay tetrahedralisation of the complex's points minus `removed`,
// with the complex's vertex ids.
std::set<Tet> rebuildWithout(const TetComplex& mesh, const std::vector<VertexId>& removed) {
  std::vector<glm::dvec3> pts;
  std::vector<VertexId> id;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (std::find(removed.begin(), removed.end(), v) == removed.end()) {
      pts.push_back(mesh.point(v));
      id.push_back(v);
    }
  return tetSet(delaunay3(pts).mesh, id);
}

::testing::AssertionResult isDelaunay(const TetComplex& mesh) {
  return testing::passes(validate3(mesh));
}

std::vector<VertexId> interiorVertices(const TetComplex& mesh) {
  std::vector<VertexId> out;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (mesh.vertexTet(v) != kNoTet && !mesh.isOnHull(v))
      out.push_back(v);
  return out;
}

TEST(RemoveVertex, RandomPointsGiveTheDelaunayWithoutTheVertex) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Delaunay3Result d = delaunay3(randomPoints(150, seed));
    const auto interior = interiorVertices(d.mesh);
    ASSERT_GT(interior.size(), 10u);
    for (std::size_t k = 0; k < interior.size(); k += 9) {
      TetComplex mesh = d.mesh;
      const VertexId v = interior[k];
      ASSERT_TRUE(removeVertex(mesh, v));
      EXPECT_EQ(mesh.vertexTet(v), kNoTet);
      ASSERT_TRUE(isDelaunay(mesh));
      EXPECT_EQ(tetSet(mesh), rebuildWithout(mesh, {v}));
    }
  }
}

TEST(RemoveVertex, SuccessiveRemovals) {
  Delaunay3Result d = delaunay3(randomPoints(200, 9));
  TetComplex& mesh = d.mesh;
  std::vector<VertexId> removed;
  for (VertexId v : interiorVertices(mesh)) {
    if (v % 3 != 0)
      continue;
    ASSERT_TRUE(removeVertex(mesh, v));
    removed.push_back(v);
  }
  ASSERT_TRUE(isDelaunay(mesh));
  EXPECT_EQ(tetSet(mesh), rebuildWithout(mesh, removed));
  // Removed vertices are not in the complex any more.
  const ComplexState before(mesh);
  EXPECT_FALSE(removeVertex(mesh, removed[0]));
  EXPECT_FALSE(removeVertex(mesh, static_cast<VertexId>(mesh.vertexCount())));
  EXPECT_TRUE(ComplexState(mesh) == before);
}

// A grid: every cube is cospherical, so the hole's retriangulation is decided
// by the perturbation, which must agree with the rebuild's.
TEST(RemoveVertex, GridVerticesUnderThePerturbation) {
  Delaunay3Result d = delaunay3(grid(5));
  const auto interior = interiorVertices(d.mesh);
  ASSERT_EQ(interior.size(), 27u);
  for (VertexId v : interior) {
    TetComplex mesh = d.mesh;
    ASSERT_TRUE(removeVertex(mesh, v));
    ASSERT_TRUE(isDelaunay(mesh));
    EXPECT_EQ(tetSet(mesh), rebuildWithout(mesh, {v}));
  }
  // All of them, one after the other.
  TetComplex mesh = d.mesh;
  for (VertexId v : interior)
    ASSERT_TRUE(removeVertex(mesh, v));
  ASSERT_TRUE(isDelaunay(mesh));
  EXPECT_EQ(tetSet(mesh), rebuildWithout(mesh, interior));
}

TEST(RemoveVertex, RefusesHullVertices) {
  Delaunay3Result d = delaunay3(randomPoints(100, 5));
  TetComplex& mesh = d.mesh;
  const ComplexState before(mesh);
  int hull = 0;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (mesh.isOnHull(v)) {
      ++hull;
      EXPECT_FALSE(removeVertex(mesh, v));
    }
  EXPECT_GT(hull, 4);
  EXPECT_TRUE(ComplexState(mesh) == before);
}

TEST(RelocateVertex, RandomMovesEqualARebuild) {
  Delaunay3Result d = delaunay3(cubeWithInterior(200, 3));
  TetComplex& mesh = d.mesh;
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0.02, 0.98);
  const auto interior = interiorVertices(mesh);
  for (int trial = 0; trial < 40; ++trial) {
    const VertexId v = interior[rng() % interior.size()];
    const glm::dvec3 to{u(rng), u(rng), u(rng)};
    ASSERT_TRUE(relocateVertex(mesh, v, to));
    EXPECT_EQ(mesh.point(v), to);
    EXPECT_FALSE(mesh.isOnHull(v));
    if (trial % 8 == 0) {
      ASSERT_TRUE(isDelaunay(mesh));
      EXPECT_EQ(tetSet(mesh), tetSet(delaunay3(mesh.points()).mesh));
    }
  }
  ASSERT_TRUE(isDelaunay(mesh));
  EXPECT_EQ(tetSet(mesh), tetSet(delaunay3(mesh.points()).mesh));
}

TEST(RelocateVertex, SmallMovesOnAGrid) {
  Delaunay3Result d = delaunay3(grid(5));
  TetComplex& mesh = d.mesh;
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (VertexId v : interiorVertices(mesh)) {
    const glm::dvec3 to = mesh.point(v) + glm::dvec3(u(rng), u(rng), u(rng));
    ASSERT_TRUE(relocateVertex(mesh, v, to));
  }
  ASSERT_TRUE(isDelaunay(mesh));
  EXPECT_EQ(tetSet(mesh), tetSet(delaunay3(mesh.points()).mesh));
  // Back onto the grid, where every tie is the perturbation's again.
  Delaunay3Result g = delaunay3(grid(5));
  for (VertexId v : interiorVertices(mesh))
    ASSERT_TRUE(relocateVertex(mesh, v, g.mesh.point(v)));
  ASSERT_TRUE(isDelaunay(mesh));
  EXPECT_EQ(tetSet(mesh), tetSet(g.mesh));
}

// The fallback where Lawson flips get stuck (this move set stuck them when
// written, see test_tet_flips.cpp): relocating the vertices one by one from
// the Delaunay complex always ends at the Delaunay tetrahedralisation.
TEST(RelocateVertex, MovesThatStuckLawsonFlips) {
  std::mt19937_64 pointRng(1000 + 169);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<glm::dvec3> p(250);
  for (auto& q : p)
    q = {unit(pointRng), unit(pointRng), unit(pointRng)};
  Delaunay3Result d = delaunay3(p);
  TetComplex& mesh = d.mesh;
  std::mt19937_64 rng(169);
  std::uniform_real_distribution<double> u(-0.09, 0.09);
  std::size_t moved = 0;
  for (VertexId v : interiorVertices(mesh)) {
    const double dx = u(rng), dy = u(rng), dz = u(rng);
    const glm::dvec3 to = mesh.point(v) + glm::dvec3(dx, dy, dz);
    if (relocateVertex(mesh, v, to)) {
      ++moved;
      continue;
    }
    // Refused: `to` must be outside the hull (checked independently: it
    // would be a hull vertex of the rebuild with it).
    std::vector<glm::dvec3> with = mesh.points();
    with.push_back(to);
    EXPECT_TRUE(delaunay3(with).mesh.isOnHull(static_cast<VertexId>(with.size() - 1)));
  }
  EXPECT_GT(moved, 100u);
  ASSERT_TRUE(isDelaunay(mesh));
  EXPECT_EQ(tetSet(mesh), tetSet(delaunay3(mesh.points()).mesh));
}

TEST(RelocateVertex, RefusedMovesChangeNothing) {
  Delaunay3Result d = delaunay3(cubeWithInterior(100, 6));
  TetComplex& mesh = d.mesh;
  const auto interior = interiorVertices(mesh);
  const VertexId v = interior[0], w = interior[1];
  const ComplexState before(mesh);
  EXPECT_FALSE(relocateVertex(mesh, 0, {0.5, 0.5, 0.5}));    // a hull vertex (a cube corner)
  EXPECT_FALSE(relocateVertex(mesh, v, {1.5, 0.5, 0.5}));    // outside
  EXPECT_FALSE(relocateVertex(mesh, v, {-0.01, 0.5, 0.5}));  // just outside
  EXPECT_FALSE(relocateVertex(mesh, v, mesh.point(w)));      // onto another vertex
  EXPECT_FALSE(relocateVertex(mesh, v, {1, 1, 1}));          // onto a hull vertex
  EXPECT_FALSE(relocateVertex(mesh, v, {0.25, 0.625, 0.0})); // on a hull face (z = 0)
  EXPECT_FALSE(relocateVertex(mesh, v, {0.5, 0.0, 0.0}));    // on a hull edge (a cube edge)
  EXPECT_FALSE(relocateVertex(mesh, v, {0.5, 0.5, 1.0}));    // on the face diagonal: a hull edge
  EXPECT_FALSE(relocateVertex(mesh, v, {0.5, 0.5, std::numeric_limits<double>::quiet_NaN()}));
  EXPECT_FALSE(relocateVertex(mesh, static_cast<VertexId>(mesh.vertexCount()), {0.5, 0.5, 0.5}));
  EXPECT_TRUE(ComplexState(mesh) == before);
  // Staying put is a successful no-op.
  EXPECT_TRUE(relocateVertex(mesh, v, mesh.point(v)));
  EXPECT_TRUE(ComplexState(mesh) == before);
  // Just inside the face is fine and leaves v interior.
  ASSERT_TRUE(relocateVertex(mesh, v, {0.25, 0.625, 1e-9}));
  EXPECT_FALSE(mesh.isOnHull(v));
  EXPECT_TRUE(isDelaunay(mesh));
  EXPECT_EQ(tetSet(mesh), tetSet(delaunay3(mesh.points()).mesh));
}

} // namespace
} // namespace vdt
