// The optimiser on a constrained Delaunay triangulation (cdt2.h): the
// vertices on segments are fixed, and after every iteration the segments are
// still edges, no unconstrained edge is illegal, and every triangle is
// positive and inside the domain.
#include "core/exact/predicates.h"
#include "core/tri/cdt2.h"
#include "core/tri/constraints2.h"
#include "core/tri/flips2.h"
#include "optim/energy/triangle_soup.h"
#include "optim/scheme/optimizer2.h"

#include <gtest/gtest.h>

#include <random>

namespace vdt {
namespace {

// The square [0,4]² with the square hole [2.5,3.5]², an interior segment
// from (0.5,2) to (2,3.5), and random free points in the domain.
struct Scene {
  Pslg pslg;
  std::vector<std::uint32_t> segmentPoints;
};

Scene squareWithHoleAndSegment() {
  Scene s;
  s.pslg.points = {{0, 0},     {4, 0},     {4, 4},     {0, 4},   {2.5, 2.5},
                   {3.5, 2.5}, {3.5, 3.5}, {2.5, 3.5}, {0.5, 2}, {2, 3.5}};
  s.pslg.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {8, 9}};
  s.pslg.holes = {{3, 3}};
  s.segmentPoints = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.05, 3.95);
  while (s.pslg.points.size() < 300) {
    const glm::dvec2 p{u(rng), u(rng)};
    if (p.x > 2.4 && p.x < 3.6 && p.y > 2.4 && p.y < 3.6)
      continue;
    s.pslg.points.push_back(p);
  }
  return s;
}

TEST(CdtOptimizer2, TriangleSoupFixesSegmentVertices) {
  const Scene s = squareWithHoleAndSegment();
  const Cdt2Result r = constrainedDelaunay2(s.pslg);
  const TriangleSoup soup = TriangleSoup::fromMesh(r.mesh);
  for (std::uint32_t i : {8u, 9u}) { // the interior segment's ends: not on the boundary, fixed all the same
    const Mesh2::VertexHandle v(static_cast<int>(r.vertexOfInput[i]));
    EXPECT_FALSE(r.mesh.is_boundary(v));
    EXPECT_EQ(soup.fixed[static_cast<std::size_t>(v.idx())], 1);
  }
  std::size_t free = 0;
  for (auto v : r.mesh.vertices()) {
    bool onSegment = r.mesh.is_boundary(v);
    for (auto e : r.mesh.ve_range(v))
      onSegment = onSegment || isConstrained(r.mesh, e);
    EXPECT_EQ(soup.fixed[static_cast<std::size_t>(v.idx())], onSegment ? 1 : 0);
    free += onSegment ? 0 : 1;
  }
  EXPECT_EQ(free, s.pslg.points.size() - s.segmentPoints.size());
}

TEST(CdtOptimizer2, IterationsKeepTheSegmentsAndTheConstrainedDelaunayProperty) {
  const Scene s = squareWithHoleAndSegment();
  const Cdt2Result r = constrainedDelaunay2(s.pslg);
  std::vector<std::pair<Mesh2::VertexHandle, Mesh2::VertexHandle>> pieces;
  for (auto e : r.mesh.edges())
    if (isConstrained(r.mesh, e)) {
      const auto h = r.mesh.halfedge_handle(e, 0);
      pieces.emplace_back(r.mesh.from_vertex_handle(h), r.mesh.to_vertex_handle(h));
    }
  ASSERT_EQ(pieces.size(), 9u);
  Optimizer2 opt(r.mesh, {});
  std::size_t flips = 0;
  for (int k = 0; k < 30 && !opt.converged(); ++k) {
    flips += opt.iterate().flips;
    const Mesh2& mesh = opt.mesh();
    for (const auto& [a, b] : pieces) {
      const auto h = mesh.find_halfedge(a, b);
      ASSERT_TRUE(h.is_valid()) << "iteration " << k << ": a segment is no longer an edge";
      EXPECT_TRUE(isConstrained(mesh, mesh.edge_handle(h)));
      EXPECT_EQ(pos2(mesh, a), pos2(r.mesh, a));
      EXPECT_EQ(pos2(mesh, b), pos2(r.mesh, b));
    }
    EXPECT_TRUE(illegalEdges(mesh).empty()) << "iteration " << k;
    for (auto f : mesh.faces()) {
      glm::dvec2 p[3];
      int j = 0;
      for (auto v : mesh.fv_range(f))
        p[j++] = pos2(mesh, v);
      ASSERT_GT(predicates::orient2d(p[0], p[1], p[2]), 0) << "iteration " << k;
      const glm::dvec2 c = (p[0] + p[1] + p[2]) / 3.0;
      EXPECT_FALSE(c.x > 2.5 && c.x < 3.5 && c.y > 2.5 && c.y < 3.5) << "a triangle in the hole";
    }
  }
  EXPECT_GT(flips, 0u); // the free vertices did move enough to flip edges
}

} // namespace
} // namespace vdt
