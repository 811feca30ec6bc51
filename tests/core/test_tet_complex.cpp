// TetComplex: fromTets builds a closed complex and refuses each kind of bad
// input with a message naming it. And the plain-mesh views: finiteTets() and
// finiteNeighbours() agree, each neighbour shares exactly the face opposite
// the vertex, and exactly the hull faces have none.
#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/tet/delaunay3.h"
#include "tet_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace vdt {
namespace {

using glm::dvec3;
using testing::grid;
using testing::randomPoints;
using testing::Tet;

// The message of the InputError fromTets throws, or "" when it accepts.
std::string refusal(std::vector<dvec3> points, const std::vector<Tet>& tets) {
  try {
    (void)TetComplex::fromTets(std::move(points), tets);
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

// The corner tet of the unit cube and points around it.
std::vector<dvec3> cornerPoints() {
  return {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.3, 0.3, -1}, {0.2, 0.2, 2}};
}

TEST(TetComplexFromTets, BuildsAClosedComplexOverTheTets) {
  // Two tets on face (0, 1, 2), the first given negatively oriented; vertex
  // 5 in no tet.
  const std::vector<Tet> tets{{1, 0, 2, 3}, {0, 1, 2, 4}};
  const TetComplex m = TetComplex::fromTets(cornerPoints(), tets);
  EXPECT_TRUE(m.isValid(false));
  EXPECT_EQ(m.finiteTetCount(), 2u);
  EXPECT_EQ(m.liveTetCount(), 2u + 6u) << "one ghost per hull face";
  for (const Tet& t : m.finiteTets())
    EXPECT_GT(predicates::orient3d(m.point(t[0]), m.point(t[1]), m.point(t[2]), m.point(t[3])), 0);
  for (VertexId v = 0; v < 5; ++v) {
    EXPECT_TRUE(m.isOnHull(v) && m.isFixed(v)) << "vertex " << v;
    EXPECT_GE(m.indexOf(m.vertexTet(v), v), 0) << "vertex " << v;
  }
  EXPECT_EQ(m.vertexTet(5), kNoTet);
  EXPECT_FALSE(m.isOnHull(5) || m.isFixed(5));
  // Only an exactly flat tet is refused: one a hair thick is a tet.
  std::vector<dvec3> thin = cornerPoints();
  thin[4] = {0.3, 0.3, -1e-300};
  EXPECT_EQ(refusal(thin, tets), "");
}

TEST(TetComplexFromTets, RefusesAnExactlyFlatTet) {
  std::vector<dvec3> p = cornerPoints();
  p[4] = {0.3, 0.3, 0}; // in the plane of face (0, 1, 2)
  EXPECT_EQ(refusal(p, {{0, 1, 2, 3}, {0, 1, 2, 4}}), "tet 1 is flat (its four vertices are coplanar)");
}

TEST(TetComplexFromTets, RefusesARepeatedVertex) {
  EXPECT_EQ(refusal(cornerPoints(), {{0, 1, 2, 3}, {0, 1, 4, 1}}), "tet 1 repeats vertex 1");
}

TEST(TetComplexFromTets, RefusesAVertexOutOfRange) {
  std::vector<dvec3> p = cornerPoints();
  p.resize(4);
  EXPECT_EQ(refusal(p, {{0, 1, 2, 3}, {0, 1, 2, 4}}), "tet 1 refers to vertex 4 of 4");
  EXPECT_EQ(refusal(p, {{0, 1, kInfinite, 3}}),
            "tet 0 refers to vertex " + std::to_string(kInfinite) + " of 4");
}

TEST(TetComplexFromTets, RefusesAFaceInMoreThanTwoTets) {
  EXPECT_EQ(refusal(cornerPoints(), {{0, 1, 2, 3}, {0, 1, 2, 4}, {0, 1, 2, 5}}),
            "face (0, 1, 2) is shared by more than two tets");
}

TEST(TetComplexFromTets, RefusesABoundaryThatIsNotAClosedManifold) {
  // Two tets that share edge (0, 1) and nothing else: four boundary faces
  // meet at that edge.
  std::vector<dvec3> p = cornerPoints();
  p[4] = {0.5, -1, -1};
  p[5] = {0.5, 0, -1};
  EXPECT_EQ(refusal(p, {{0, 1, 2, 3}, {0, 1, 4, 5}}),
            "the mesh boundary is not a closed manifold surface at edge (0, 1)");
}

Tet faceOpposite(const Tet& t, std::size_t i) {
  Tet f = t;
  f[i] = kNoVertex;
  std::sort(f.begin(), f.end());
  return f;
}

void expectNeighboursAreSharedFaces(const TetComplex& mesh) {
  const std::vector<Tet> tets = mesh.finiteTets();
  const TetNeighbours nb = mesh.finiteNeighbours();
  ASSERT_EQ(nb.size(), tets.size());
  std::size_t open = 0;
  for (std::size_t t = 0; t < tets.size(); ++t)
    for (std::size_t i = 0; i < 4; ++i) {
      const std::int32_t n = nb[t][i];
      if (n < 0) {
        ++open;
        continue;
      }
      ASSERT_LT(std::size_t(n), tets.size());
      const std::size_t u = std::size_t(n);
      // u has t's face i, and names t across it.
      const auto back = std::find(nb[u].begin(), nb[u].end(), std::int32_t(t));
      ASSERT_NE(back, nb[u].end()) << "tet " << t << " face " << i;
      const std::size_t j = std::size_t(back - nb[u].begin());
      EXPECT_EQ(faceOpposite(tets[t], i), faceOpposite(tets[u], j)) << "tet " << t << " face " << i;
    }
  // The open faces are the hull's: one ghost tet each.
  std::size_t ghosts = 0;
  for (TetId t = 0; t < mesh.tetSlots(); ++t)
    ghosts += mesh.isLive(t) && mesh.isGhost(t) ? 1 : 0;
  EXPECT_EQ(open, ghosts);
}

TEST(TetComplex, FiniteNeighboursAreTheSharedFaces) {
  expectNeighboursAreSharedFaces(delaunay3(randomPoints(400, 3)).mesh);
  expectNeighboursAreSharedFaces(delaunay3(grid(4)).mesh); // cospherical everywhere
}

TEST(TetComplex, FiniteNeighboursSkipFreedSlots) {
  // Insertion frees and reuses slots; the indices still follow finiteTets().
  TetComplex mesh = delaunay3(randomPoints(200, 5)).mesh;
  const VertexId v = mesh.addPoint({0.5, 0.5, 0.5});
  ASSERT_NE(insertVertex(mesh, v, mesh.vertexTet(0)), kNoTet);
  expectNeighboursAreSharedFaces(mesh);
}

} // namespace
} // namespace vdt
