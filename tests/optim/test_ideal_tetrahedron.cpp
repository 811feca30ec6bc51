// The upper half-space picture of a triangle's ideal tetrahedron: the arcs
// lie on the hemisphere and in the walls, the floor on the hemisphere above
// the triangle, the angles between the walls are the triangle's, and the
// volume is its energy.
#include "core/tri/quality2.h"
#include "optim/energy/ideal_tetrahedron.h"
#include "optim/energy/triangle_energy.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <numbers>

namespace vdt {
namespace {

double cross2(const glm::dvec2& a, const glm::dvec2& b) {
  return a.x * b.y - a.y * b.x;
}

class IdealTetrahedronOf : public ::testing::TestWithParam<std::array<glm::dvec2, 3>> {};

TEST_P(IdealTetrahedronOf, ArcsAndFloorLieOnTheHemisphereInsideTheWalls) {
  const auto [a, b, c] = GetParam();
  const IdealTetrahedron t = idealTetrahedron(a, b, c);
  for (const auto& v : t.vertices)
    EXPECT_NEAR(glm::length(v), 1.0, 1e-12);
  for (int i = 0; i < 3; ++i) {
    const glm::dvec2 p = t.vertices[std::size_t(i)], q = t.vertices[std::size_t((i + 1) % 3)];
    const auto& arc = t.arcs[std::size_t(i)];
    EXPECT_NEAR(glm::distance(glm::dvec2(arc.front()), p), 0.0, 1e-12);
    EXPECT_NEAR(glm::distance(glm::dvec2(arc.back()), q), 0.0, 1e-12);
    for (const auto& x : arc) {
      EXPECT_NEAR(glm::length(x), 1.0, 1e-12);                   // on the hemisphere
      EXPECT_NEAR(cross2(q - p, glm::dvec2(x) - p), 0.0, 1e-12); // in the wall's vertical plane
      EXPECT_GE(x.z, -1e-15);
    }
  }
  for (const auto& tri : t.floor)
    for (const auto& x : tri) {
      EXPECT_NEAR(glm::length(x), 1.0, 1e-12);
      for (int i = 0; i < 3; ++i) // above the triangle: left of every edge
        EXPECT_GE(cross2(t.vertices[std::size_t((i + 1) % 3)] - t.vertices[std::size_t(i)],
                         glm::dvec2(x) - t.vertices[std::size_t(i)]),
                  -1e-12);
    }
}

TEST_P(IdealTetrahedronOf, TheWallsMeetAtTheTrianglesAnglesAndTheVolumeIsItsEnergy) {
  const auto [a, b, c] = GetParam();
  const IdealTetrahedron t = idealTetrahedron(a, b, c);
  const auto angles = angles2(a, b, c);
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(t.angles[std::size_t(i)], angles[std::size_t(i)], 1e-12) << "vertex " << i;
    sum += t.angles[std::size_t(i)];
  }
  EXPECT_NEAR(sum, std::numbers::pi, 1e-12);
  EXPECT_NEAR(t.volume, triangleEnergy(a, b, c), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    Triangles, IdealTetrahedronOf,
    ::testing::Values(std::array<glm::dvec2, 3>{glm::dvec2(0, 0), glm::dvec2(1, 0),
                                                glm::dvec2(0.5, std::sqrt(3.0) / 2)},
                      std::array<glm::dvec2, 3>{glm::dvec2(3, 1), glm::dvec2(7, 2), glm::dvec2(2, 4)},
                      // obtuse: the circumcentre lies outside the triangle
                      std::array<glm::dvec2, 3>{glm::dvec2(0, 0), glm::dvec2(10, 0), glm::dvec2(5, 0.4)},
                      std::array<glm::dvec2, 3>{glm::dvec2(1e6, 1e6), glm::dvec2(1e6 + 1e-3, 1e6),
                                                glm::dvec2(1e6, 1e6 + 2e-3)}));

TEST(IdealTetrahedron, TheEquilateralTriangleHasTheLargestVolume) {
  const IdealTetrahedron eq = idealTetrahedron({0, 0}, {1, 0}, {0.5, std::sqrt(3.0) / 2});
  EXPECT_NEAR(eq.volume, kTriangleEnergyMax, 1e-12);
  const IdealTetrahedron other = idealTetrahedron({0, 0}, {1, 0}, {0.3, 0.6});
  EXPECT_LT(other.volume, eq.volume);
}

} // namespace
} // namespace vdt
