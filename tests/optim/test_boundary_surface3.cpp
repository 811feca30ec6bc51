// The smooth surface a curved boundary's vertices slide on
// (boundary_surface3.h): on the hull of points on the unit sphere, its PN
// patches pass through the input's vertices, stay far closer to the sphere
// than the flat faces do, and give radial normals.
#include "core/tet/delaunay3.h"
#include "optim/scheme/boundary_surface3.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace vdt {
namespace {

TetComplex ballMesh() {
  // 600 points on the unit sphere (a Fibonacci lattice), 200 inside.
  std::vector<glm::dvec3> p;
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < 600; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / 600.0, r = std::sqrt(1.0 - z * z);
    p.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int i = 0; i < 200; ++i)
    p.emplace_back(u(rng), u(rng), u(rng));
  return delaunay3(p).mesh;
}

TEST(BoundarySurface3, PatchesThroughTheVerticesCloseToTheSphere) {
  const TetComplex mesh = ballMesh();
  BoundarySurface3 surface(mesh);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worstLifted = 0.0, worstChord = 0.0;
  int tracked = 0;
  for (VertexId v = 0; v < 600; ++v) {
    ASSERT_TRUE(mesh.isOnHull(v));
    ASSERT_TRUE(surface.smoothAt(v, 30.0)) << "vertex " << v;
    surface.track(v);
    ++tracked;
    const glm::dvec3 p = mesh.point(v);
    EXPECT_LT(glm::length(surface.lift(v, p) - p), 1e-12) << "an input vertex is on its own surface";
    EXPECT_GT(glm::dot(surface.normal(v), p), 0.9999) << "the normal at a vertex is radial (Max's weights)";
    // Moves of a fraction of the spacing (about 0.14) in the tangent plane.
    for (int k = 0; k < 5; ++k) {
      glm::dvec3 d(u(rng), u(rng), u(rng));
      d -= glm::dot(d, p) * p;
      const glm::dvec3 q = p + 0.05 * d;
      worstLifted = std::max(worstLifted, std::abs(glm::length(surface.lift(v, q)) - 1.0));
      worstChord = std::max(worstChord, std::abs(glm::length(q) - 1.0));
    }
  }
  EXPECT_EQ(tracked, 600);
  EXPECT_LT(worstLifted, 2e-4);
  EXPECT_LT(worstLifted, 0.2 * worstChord) << "lifting must beat staying in the tangent plane";
}

TEST(BoundarySurface3, AFeatureEdgeIsNotSmooth) {
  // The cube's hull: every vertex on an edge or a corner has faces meeting
  // at 90°; those in the middle of a face would be flat, which the slide
  // handles as a plane, but a 2x2x2 grid has only corners.
  std::vector<glm::dvec3> p;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k)
        p.emplace_back(i, j, k);
  p.emplace_back(0.5, 0.5, 0.5);
  const TetComplex mesh = delaunay3(p).mesh;
  BoundarySurface3 surface(mesh);
  for (VertexId v = 0; v < 8; ++v)
    EXPECT_FALSE(surface.smoothAt(v, 30.0)) << "corner " << v;
}

} // namespace
} // namespace vdt
