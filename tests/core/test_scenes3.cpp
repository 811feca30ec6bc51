#include "core/base/errors.h"
#include "core/points/scenes.h"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

using vdt::makeScene;

namespace {

using Key = std::array<std::uint64_t, 3>;

Key key(const glm::dvec3& p) {
  return {std::bit_cast<std::uint64_t>(p.x), std::bit_cast<std::uint64_t>(p.y),
          std::bit_cast<std::uint64_t>(p.z)};
}

std::size_t distinct(const std::vector<glm::dvec3>& pts) {
  std::set<Key> keys;
  for (const auto& p : pts)
    keys.insert(key(p));
  return keys.size();
}

bool onSurface(const glm::dvec3& p) {
  for (int k = 0; k < 3; ++k)
    if (p[k] == 0.0 || p[k] == 1.0)
      return true;
  return false;
}

// The grid of k points per edge on the cube's six faces, built face by face
// (each face's full k x k grid; the set merges shared edges and corners).
std::set<Key> surfaceGrid(std::size_t k) {
  std::set<Key> grid;
  const double s = double(k - 1);
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {0.0, 1.0})
      for (std::size_t a = 0; a < k; ++a)
        for (std::size_t b = 0; b < k; ++b) {
          glm::dvec3 p;
          p[axis] = side;
          p[(axis + 1) % 3] = double(a) / s;
          p[(axis + 2) % 3] = double(b) / s;
          grid.insert(key(p));
        }
  return grid;
}

TEST(Scenes3, CubeIsNUniformPointsInTheUnitCubeReproducibly) {
  EXPECT_EQ(vdt::sceneDimension("cube"), 3);
  EXPECT_EQ(vdt::sceneDimension("cube-shell"), 3);
  const auto a = makeScene({"cube", 5000, 7});
  ASSERT_EQ(a.size(), 5000u);
  glm::dvec3 mean(0.0);
  std::array<int, 8> octants{};
  for (const auto& p : a) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(p[k], 0.0);
      EXPECT_LE(p[k], 1.0);
    }
    mean += p;
    ++octants[static_cast<std::size_t>((p.x >= 0.5) + 2 * (p.y >= 0.5) + 4 * (p.z >= 0.5))];
  }
  mean /= 5000.0;
  // Uniform: mean (0.5, 0.5, 0.5) within 5 standard errors (0.29/sqrt(5000)),
  // every octant near 625 (binomial sd ~ 23).
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(mean[k], 0.5, 5 * 0.2887 / std::sqrt(5000.0));
  for (int n : octants)
    EXPECT_NEAR(n, 625, 5 * 23.4);

  const auto again = makeScene({"cube", 5000, 7});
  const auto other = makeScene({"cube", 5000, 8});
  std::size_t same = 0, differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    same += key(a[i]) == key(again[i]);
    differ += key(a[i]) != key(other[i]);
  }
  EXPECT_EQ(same, a.size());
  EXPECT_EQ(differ, a.size());
  EXPECT_EQ(distinct(a), a.size());
}

TEST(Scenes3, CubeShellHasTheSurfaceGridThenStrictlyInteriorPoints) {
  for (std::size_t n : {1000u, 2000u, 343u, 5000u}) {
    const auto pts = makeScene({"cube-shell", n, 3});
    ASSERT_EQ(pts.size(), n);
    const auto k = static_cast<std::size_t>(std::lround(std::cbrt(double(n))));
    const std::set<Key> grid = surfaceGrid(k);
    ASSERT_EQ(grid.size(), 6 * k * k - 12 * k + 8);
    std::set<Key> surface;
    std::size_t i = 0;
    for (; i < pts.size() && onSurface(pts[i]); ++i)
      surface.insert(key(pts[i]));
    EXPECT_EQ(i, grid.size()) << "n = " << n << ": the grid comes first, then the inside";
    EXPECT_EQ(surface, grid) << "n = " << n; // exactly j/(k-1) coordinates, no duplicates
    for (; i < pts.size(); ++i)
      for (int c = 0; c < 3; ++c) {
        EXPECT_GT(pts[i][c], 0.0);
        EXPECT_LT(pts[i][c], 1.0);
      }
    EXPECT_EQ(distinct(pts), n);
  }
}

TEST(Scenes3, CubeShellAtSmallNKeepsOnePointInside) {
  // round(cbrt(N)) alone would give k = 3 (26 grid points) for N = 16..26;
  // the grid shrinks instead, so every N from 9 up works.
  for (std::size_t n = 9; n <= 130; ++n) {
    const auto pts = makeScene({"cube-shell", n, 1});
    ASSERT_EQ(pts.size(), n);
    std::size_t surface = 0, inside = 0;
    for (const auto& p : pts) {
      if (onSurface(p)) {
        ++surface;
      } else {
        ++inside;
        for (int c = 0; c < 3; ++c)
          EXPECT_TRUE(p[c] > 0.0 && p[c] < 1.0);
      }
    }
    EXPECT_GE(inside, 1u) << "n = " << n;
    // The surface is a complete grid of some k >= 2, no larger than round(cbrt(N)).
    bool isGrid = false;
    for (std::size_t k = 2; k <= 5 && !isGrid; ++k) {
      if (surface != 6 * k * k - 12 * k + 8)
        continue;
      const std::set<Key> grid = surfaceGrid(k);
      std::set<Key> got;
      for (const auto& p : pts)
        if (onSurface(p))
          got.insert(key(p));
      isGrid = got == grid;
      EXPECT_LE(double(k), std::round(std::cbrt(double(n)))) << "n = " << n;
    }
    EXPECT_TRUE(isGrid) << "n = " << n << ": " << surface << " surface points";
  }
}

TEST(Scenes3, TooFewPointsThrow) {
  EXPECT_THROW(makeScene({"cube-shell", 8, 1}), vdt::InputError);
  EXPECT_THROW(makeScene({"cube-shell", 0, 1}), vdt::InputError);
  try {
    makeScene({"cube-shell", 5, 1});
    ADD_FAILURE() << "no error";
  } catch (const vdt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at least 9"), std::string::npos) << e.what();
  }
  EXPECT_THROW(makeScene({"cube", 3, 1}), vdt::InputError);
  EXPECT_EQ(makeScene({"cube", 4, 1}).size(), 4u);
  EXPECT_THROW(makeScene({"sphere", 100, 1}), vdt::InputError);
}

TEST(Scenes3, CubeShellIsReproducible) {
  const auto a = makeScene({"cube-shell", 800, 11});
  const auto b = makeScene({"cube-shell", 800, 11});
  const auto c = makeScene({"cube-shell", 800, 12});
  ASSERT_EQ(a.size(), b.size());
  std::size_t interiorDiffer = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(key(a[i]), key(b[i]));
    interiorDiffer += !onSurface(a[i]) && key(a[i]) != key(c[i]);
  }
  EXPECT_EQ(interiorDiffer, 800u - 386u); // k = 9: 386 grid points, the same for both seeds
}

} // namespace
