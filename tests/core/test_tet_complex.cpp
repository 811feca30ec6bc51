// TetComplex's plain-mesh views: finiteTets() and finiteNeighbours() agree,
// each neighbour shares exactly the face opposite the vertex, and exactly
// the hull faces have none.
#include "core/tet/delaunay3.h"
#include "tet_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace vdt {
namespace {

using testing::grid;
using testing::randomPoints;
using testing::Tet;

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
