// --boundary slide (boundary_slide.h): boundary vertices on straight sides
// (2D) or flat facets and creases (3D) move along them; corners stay; the
// domain is kept exactly on the square and the cube, whose sides are
// axis-aligned (the projection onto a unit axis is exact); the mesh stays
// valid and Delaunay with its convex hull.
#include "core/tet/validate3.h"
#include "core/tri/validate2.h"
#include "optim/report/evaluate2.h"
#include "optim/report/evaluate3.h"
#include "optim/scheme/optimizer2.h"
#include "optim/scheme/optimizer3.h"

#include "scene_mesh_test_util.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace vdt {
namespace {

using vdt_test::sceneMesh2;
using vdt_test::sceneMesh3;

Optimizer2Options sliding() {
  Optimizer2Options o;
  o.slideBoundary = true;
  return o;
}

bool onSquareSide(const glm::dvec2& p) {
  return (p.x == 0.0 || p.x == 1.0) ? (p.y >= 0.0 && p.y <= 1.0)
                                    : (p.y == 0.0 || p.y == 1.0) && p.x >= 0.0 && p.x <= 1.0;
}

TEST(BoundarySlide2, SquareSideVerticesSlideAndTheSquareStays) {
  for (std::uint64_t seed : {1u, 2u}) {
    const Mesh2 start = sceneMesh2("square", 1500, seed);
    Optimizer2 opt(Mesh2(start), sliding());
    EXPECT_GT(opt.slidingVertices(), 100u); // every side vertex but the 4 corners
    for (int k = 0; k < 300 && !opt.converged(); ++k) {
      opt.iterate();
      const Validation v = validate2(opt.mesh(), {.requireDelaunay = true, .requireConvexHull = true});
      ASSERT_TRUE(v.ok) << "seed " << seed << ", iteration " << k + 1 << ": " << v.firstProblem();
    }
    const Mesh2& end = opt.mesh();
    int slid = 0;
    for (auto w : start.vertices()) {
      if (!start.is_boundary(w))
        continue;
      const glm::dvec2 a = pos2(start, w), b = pos2(end, w);
      ASSERT_TRUE(onSquareSide(b)) << "vertex " << w.idx() << " left the square's boundary";
      ASSERT_TRUE(end.is_boundary(w));
      const bool corner = (a.x == 0.0 || a.x == 1.0) && (a.y == 0.0 || a.y == 1.0);
      if (corner) {
        EXPECT_EQ(a, b) << "corner " << w.idx() << " moved";
      }
      // Along its own side only: the coordinate that is 0 or 1 stays.
      if (a.x == 0.0 || a.x == 1.0) {
        EXPECT_EQ(b.x, a.x);
      } else {
        EXPECT_EQ(b.y, a.y);
      }
      slid += a != b ? 1 : 0;
    }
    EXPECT_GT(slid, 50) << "seed " << seed;
    EXPECT_GT(evaluate2(end).energy, evaluate2(start).energy);
    EXPECT_GE(evaluate2(end).angleMinDeg, evaluate2(start).angleMinDeg); // never worse, sliding too
  }
}

TEST(BoundarySlide2, ACurvedBoundaryHasNoStraightSideToSlideOn) {
  // The disk's hull is a polygon of random points: every vertex a corner.
  Optimizer2 opt(sceneMesh2("disk", 800, 1), sliding());
  EXPECT_EQ(opt.slidingVertices(), 0u);
}

TEST(BoundarySlide2, OnlyTheFastHyperbolicAscentSlides) {
  Optimizer2Options thesis = sliding();
  thesis.scheme = Scheme::Thesis;
  Optimizer2Options odt = sliding();
  odt.energy = Energy::Odt;
  EXPECT_EQ(Optimizer2(sceneMesh2("square", 400, 1), thesis).slidingVertices(), 0u);
  EXPECT_EQ(Optimizer2(sceneMesh2("square", 400, 1), odt).slidingVertices(), 0u);
}

// Which of x, y, z are 0 or 1: the cube faces a point of the shell is on.
int boundaryCoordinates(const glm::dvec3& p) {
  int n = 0;
  for (int a = 0; a < 3; ++a)
    n += (p[a] == 0.0 || p[a] == 1.0) ? 1 : 0;
  return n;
}

TEST(BoundarySlide3, CubeShellVerticesSlideWithinTheirFacesAndAlongTheEdges) {
  // The cube's faces and edges are axis-aligned: a face vertex keeps its one
  // boundary coordinate, an edge vertex its two, a corner all three; the
  // volume stays 1 and the complex Delaunay with its convex hull (the hull
  // facets' triangulations, which flips never touch, come from the rebuild).
  Optimizer3Options o;
  o.slideBoundary = true;
  const TetComplex start = sceneMesh3("cube-shell", 1200, 1);
  Optimizer3 opt(TetComplex(start), o);
  EXPECT_GT(opt.slidingVertices(), 200u);
  const double minBefore = evaluate3(start).dihedralMinDeg;
  for (int k = 0; k < 60 && !opt.converged(); ++k) {
    opt.iterate();
    const Validation v = validate3(opt.mesh());
    ASSERT_TRUE(v.ok) << "iteration " << k + 1 << ": " << v.firstProblem();
    ASSERT_GE(evaluate3(opt.mesh()).dihedralMinDeg, minBefore - 1e-9) << "iteration " << k + 1;
  }
  const TetComplex& end = opt.mesh();
  int slid = 0;
  for (VertexId w = 0; w < start.vertexCount(); ++w) {
    const glm::dvec3 a = start.point(w), b = end.point(w);
    const int fixedCoordinates = boundaryCoordinates(a);
    if (fixedCoordinates == 0)
      continue;
    for (int axis = 0; axis < 3; ++axis)
      if (a[axis] == 0.0 || a[axis] == 1.0) {
        ASSERT_EQ(b[axis], a[axis]) << "vertex " << w << " left its face";
      }
    if (fixedCoordinates == 3) {
      EXPECT_EQ(a, b) << "corner " << w << " moved";
    }
    slid += a != b ? 1 : 0;
  }
  EXPECT_GT(slid, 100);
  double volume = 0.0;
  for (const auto& t : end.finiteTets()) {
    const auto& P = end.points();
    volume += glm::dot(P[t[1]] - P[t[0]], glm::cross(P[t[2]] - P[t[0]], P[t[3]] - P[t[0]])) / 6.0;
  }
  EXPECT_NEAR(std::abs(volume), 1.0, 1e-12); // (orient3d > 0 is this formula negative)
  EXPECT_GT(evaluate3(end).energy, evaluate3(start).energy);
}

TEST(BoundarySlide3, TheRandomCubesHullHasNoFlatFacetToSlideIn) {
  // The cube scene's hull is that of random points: every vertex a corner.
  Optimizer3Options o;
  o.slideBoundary = true;
  EXPECT_EQ(Optimizer3(sceneMesh3("cube", 500, 1), o).slidingVertices(), 0u);
}

} // namespace
} // namespace vdt
