// --refine-hull (hull_refine2.h): interior vertices of a point cloud's mesh
// moved onto its long hull edges. The vertex count, the hull's corners and
// its area (to 1e-9) stay; the moved vertices are on the new hull, which is
// strictly convex at each of them (exact orient2d); the mesh is Delaunay.
#include "core/exact/predicates.h"
#include "core/tri/validate2.h"
#include "optim/scheme/hull_refine2.h"

#include "scene_mesh_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <glm/geometric.hpp>
#include <string>
#include <vector>

namespace vdt {
namespace {

using vdt_test::meshArea;
using vdt_test::sceneMesh2;

// The boundary loop as vertex indices, in the boundary halfedges' order.
std::vector<int> hullLoop(const Mesh2& mesh) {
  std::vector<int> loop;
  Mesh2::HalfedgeHandle first;
  for (auto h : mesh.halfedges())
    if (mesh.is_boundary(h)) {
      first = h;
      break;
    }
  auto h = first;
  do {
    loop.push_back(mesh.from_vertex_handle(h).idx());
    h = mesh.next_halfedge_handle(h);
  } while (h != first);
  return loop;
}

double longestHullEdge(const Mesh2& mesh) {
  double longest = 0.0;
  for (auto e : mesh.edges())
    if (mesh.is_boundary(e)) {
      const auto h = mesh.halfedge_handle(e, 0);
      longest = std::max(longest, glm::length(pos2(mesh, mesh.to_vertex_handle(h)) -
                                              pos2(mesh, mesh.from_vertex_handle(h))));
    }
  return longest;
}

Mesh2 meshOf(const std::vector<glm::dvec2>& points) {
  return delaunay2(points).mesh;
}

void expectRefinedHull(const Mesh2& before, const Mesh2& after, const HullRefineReport2& r,
                       const std::string& what) {
  ASSERT_EQ(after.n_vertices(), before.n_vertices()) << what;
  const Validation v = validate2(after, {.requireDelaunay = true, .requireConvexHull = true});
  EXPECT_TRUE(v.ok) << what << ": " << v.firstProblem();
  std::size_t moved = 0, boundaryBefore = 0, boundaryAfter = 0;
  for (auto w : before.vertices()) {
    const auto w2 = Mesh2::VertexHandle(w.idx());
    boundaryBefore += before.is_boundary(w) ? 1 : 0;
    boundaryAfter += after.is_boundary(w2) ? 1 : 0;
    if (before.is_boundary(w)) { // every hull vertex stays, on the hull, where it was
      EXPECT_TRUE(after.is_boundary(w2)) << what << ": hull vertex " << w.idx();
      EXPECT_EQ(pos2(after, w2), pos2(before, w)) << what;
    } else if (pos2(after, w2) != pos2(before, w)) { // a moved vertex is on the new hull
      ++moved;
      EXPECT_TRUE(after.is_boundary(w2)) << what << ": moved vertex " << w.idx();
    }
  }
  EXPECT_EQ(moved, r.verticesMoved) << what;
  EXPECT_EQ(boundaryAfter, boundaryBefore + moved) << what;
  // The moved vertices lie on or just outside the old edges: the area grows
  // (up to the rounding of the sums), by under 1e-9 of itself.
  EXPECT_GE(meshArea(after), meshArea(before) * (1.0 - 1e-14)) << what;
  EXPECT_LE(meshArea(after) - meshArea(before), 1e-9 * meshArea(before)) << what;
  // Convex at every hull vertex (exact): each turn the same way or none (a
  // straight side); moved vertices bulged out or exactly on their edge.
  const std::vector<int> loop = hullLoop(after);
  const std::size_t m = loop.size();
  int turn = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const auto at = [&](std::size_t j) { return pos2(after, Mesh2::VertexHandle(loop[j % m])); };
    const int o = predicates::orient2d(at(i + m - 1), at(i), at(i + 1));
    if (turn == 0)
      turn = o;
    EXPECT_TRUE(o == 0 || o == turn) << what << ": hull vertex " << loop[i] << " reflex";
  }
}

TEST(HullRefine2, MovesInteriorVerticesOntoTheLongHullEdgesOfRandomPoints) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const std::string what = "disk 3000, seed " + std::to_string(seed);
    const Mesh2 before = sceneMesh2("disk", 3000, seed);
    Mesh2 after = before;
    const HullRefineReport2 r = refineHull2(after);
    ASSERT_GT(r.verticesMoved, 20u) << what; // the hull of 3000 random points has ~50 edges
    expectRefinedHull(before, after, r, what);
    // No hull edge is left much longer than the spacing the vertices aimed at.
    EXPECT_GT(longestHullEdge(before), 3.0 * r.spacing) << what;
    EXPECT_LT(longestHullEdge(after), 1.6 * r.spacing) << what;
  }
}

TEST(HullRefine2, AxisAlignedSidesAndCollinearHullPoints) {
  // A square's four corners and random points inside: four long sides, each
  // split into a chain that bulges out by rounding-sized amounts only.
  std::vector<glm::dvec2> points{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const auto& q : makeScene({"disk", 800, 5}))
    points.emplace_back(0.5 + 0.45 * q.x, 0.5 + 0.45 * q.y);
  const Mesh2 square = meshOf(points);
  Mesh2 after = square;
  const HullRefineReport2 r = refineHull2(after);
  EXPECT_EQ(r.edgesSplit, 4u);
  expectRefinedHull(square, after, r, "square");
  EXPECT_NEAR(meshArea(after), meshArea(square), 1e-14); // exactly on the sides: nothing bulges
  for (auto v : after.vertices()) {
    const glm::dvec2 p = pos2(after, v);
    EXPECT_TRUE(p.x >= -1e-9 && p.x <= 1 + 1e-9 && p.y >= -1e-9 && p.y <= 1 + 1e-9) << p.x << " " << p.y;
  }
  // Collinear points on the sides already (a grid's border): the corners
  // next to them are not strictly convex, and nothing there may bulge.
  std::vector<glm::dvec2> grid;
  for (int i = 0; i <= 10; ++i) {
    grid.push_back({i / 10.0, 0.0});
    grid.push_back({i / 10.0, 1.0});
  }
  for (const auto& q : makeScene({"disk", 3000, 6}))
    grid.emplace_back(0.5 + 0.45 * q.x, 0.5 + 0.45 * q.y);
  grid.push_back({0.0, 0.5});
  grid.push_back({1.0, 0.5});
  const Mesh2 sides = meshOf(grid);
  Mesh2 refined = sides;
  const HullRefineReport2 g = refineHull2(refined);
  // The border's 24 edges are 6 to 29 spacings long and axis-aligned: split exactly
  // on their lines, with the collinear corners as they were.
  EXPECT_EQ(g.edgesSplit, 24u) << g.edgesKept << " kept, " << g.verticesMoved << " moved";
  expectRefinedHull(sides, refined, g, "grid border");
}

TEST(HullRefine2, LeavesAFineHullAndATinyCloudAsTheyAre) {
  for (const char* domain : {"disk-ring", "square"}) {
    const Mesh2 before = sceneMesh2(domain, 2000, 1);
    Mesh2 after = before;
    const HullRefineReport2 r = refineHull2(after);
    EXPECT_EQ(r.verticesMoved, 0u) << domain;
    for (auto v : before.vertices())
      ASSERT_EQ(pos2(after, v), pos2(before, v)) << domain;
  }
  // One interior vertex: a quarter of the interior is none.
  const Mesh2 four = sceneMesh2("disk", 4, 1);
  Mesh2 after = four;
  EXPECT_EQ(refineHull2(after).verticesMoved, 0u);
}

} // namespace
} // namespace vdt
