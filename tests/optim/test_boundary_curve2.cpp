// The smooth curve a curved 2D boundary's vertices slide on
// (boundary_curve2.h): on the hull of points on the unit circle, its Hermite
// segments pass through the input's vertices with the circle's tangents and
// stay far closer to the circle than the chords do.
#include "core/tri/delaunay2.h"
#include "optim/scheme/boundary_curve2.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace vdt {
namespace {

TEST(BoundaryCurve2, HermiteSegmentsThroughTheVerticesCloseToTheCircle) {
  // 80 points on the unit circle (unevenly spaced), 100 inside.
  std::vector<glm::dvec2> p;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3), inside(-0.6, 0.6);
  for (int i = 0; i < 80; ++i) {
    const double a = 2.0 * 3.14159265358979323846 * (i + jitter(rng)) / 80.0;
    p.emplace_back(std::cos(a), std::sin(a));
  }
  for (int i = 0; i < 100; ++i)
    p.emplace_back(inside(rng), inside(rng));
  const Mesh2 mesh = delaunay2(p).mesh;
  BoundaryCurve2 curve(mesh);
  double worstLifted = 0.0, worstChord = 0.0;
  int tracked = 0;
  for (auto v : mesh.vertices()) {
    if (!mesh.is_boundary(v))
      continue;
    const auto vi = static_cast<std::uint32_t>(v.idx());
    ASSERT_TRUE(curve.smoothAt(vi, 30.0)) << "vertex " << vi;
    curve.track(vi);
    ++tracked;
    const glm::dvec2 q = pos2(mesh, v);
    EXPECT_LT(glm::length(curve.lift(vi, q) - q), 1e-12) << "an input vertex is on its own curve";
    EXPECT_LT(std::abs(glm::dot(curve.tangent(vi), q)), 1e-9) << "the circle's tangent at its points";
    for (double f : {-0.04, -0.02, 0.02, 0.04}) { // along the tangent, within a spacing (0.08)
      const glm::dvec2 moved = q + f * curve.tangent(vi);
      worstLifted = std::max(worstLifted, std::abs(glm::length(curve.lift(vi, moved)) - 1.0));
      worstChord = std::max(worstChord, std::abs(glm::length(moved) - 1.0));
    }
  }
  EXPECT_EQ(tracked, 80);
  EXPECT_LT(worstLifted, 1e-4);
  EXPECT_LT(worstLifted, 0.1 * worstChord);
}

} // namespace
} // namespace vdt
