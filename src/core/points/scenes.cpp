#include "core/points/scenes.h"

#include "core/base/errors.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace vdt {

int sceneDimension(const std::string& domain) {
  if (domain == "disk" || domain == "disk-ring" || domain == "square")
    return 2;
  if (domain == "cube" || domain == "cube-shell")
    return 3;
  throw InputError("unknown domain '" + domain + "' (expected disk, disk-ring, square, cube or cube-shell)");
}

namespace {

// Points on the unit cube's surface grid with k points per edge.
std::size_t cubeSurfaceCount(std::size_t k) {
  return k * k * k - (k - 2) * (k - 2) * (k - 2);
}

std::vector<glm::dvec3> makeScene3(const SceneSpec& spec) {
  if (spec.n < 4)
    throw InputError("a 3D scene needs at least 4 points, got " + std::to_string(spec.n));
  // The same generator and draws as the 2D scenes, for the same reason.
  std::mt19937_64 rng(spec.seed);
  auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  std::vector<glm::dvec3> pts;
  pts.reserve(spec.n);

  if (spec.domain == "cube") {
    while (pts.size() < spec.n) {
      const double x = uniform(), y = uniform(), z = uniform();
      pts.emplace_back(x, y, z);
    }
    return pts;
  }

  // cube-shell: k = round(cbrt(N)) points per edge makes the surface spacing
  // 1/(k-1) match the interior's mean spacing N^(-1/3). At small N the grid
  // alone can reach N (k = 3 has 26 points, so N = 20 would have none
  // inside): k then shrinks until at least one point is left for the inside,
  // which keeps the smallest valid N at 9 instead of a patchwork of gaps.
  const std::size_t minimum = cubeSurfaceCount(2) + 1;
  if (spec.n < minimum)
    throw InputError("domain 'cube-shell' needs at least " + std::to_string(minimum) +
                     " points (the 8 corners and one inside), got " + std::to_string(spec.n));
  auto k = static_cast<std::size_t>(std::max(2L, std::lround(std::cbrt(double(spec.n)))));
  while (cubeSurfaceCount(k) >= spec.n)
    --k;
  // j/(k-1) is exact at j = 0 and j = k-1, so the faces hold exactly 0 and 1.
  const double step = double(k - 1);
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = 0; j < k; ++j)
      for (std::size_t l = 0; l < k; ++l) {
        const bool onFace = i == 0 || j == 0 || l == 0 || i == k - 1 || j == k - 1 || l == k - 1;
        if (onFace)
          pts.emplace_back(double(i) / step, double(j) / step, double(l) / step);
      }
  while (pts.size() < spec.n) {
    const double x = uniform(), y = uniform(), z = uniform();
    if (x > 0.0 && y > 0.0 && z > 0.0) // uniform() < 1 already
      pts.emplace_back(x, y, z);
  }
  return pts;
}

} // namespace

std::vector<glm::dvec3> makeScene(const SceneSpec& spec) {
  if (sceneDimension(spec.domain) == 3)
    return makeScene3(spec);
  if (spec.n < 3)
    throw InputError("a scene needs at least 3 points, got " + std::to_string(spec.n));

  // A fixed generator and hand-rolled uniform draws: std::uniform_real_distribution
  // is implementation-defined, and scenes must be identical everywhere.
  std::mt19937_64 rng(spec.seed);
  auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  std::vector<glm::dvec3> pts;
  pts.reserve(spec.n);
  const double pi = std::numbers::pi;

  auto insideDisk = [&] {
    for (;;) { // rejection sampling keeps the density exactly uniform
      const double x = 2 * uniform() - 1, y = 2 * uniform() - 1;
      if (x * x + y * y < 1.0)
        return glm::dvec3(x, y, 0.0);
    }
  };

  if (spec.domain == "disk") {
    while (pts.size() < spec.n)
      pts.push_back(insideDisk());
  } else if (spec.domain == "disk-ring") {
    // round(2π·√(N/π)) points on the circle: their spacing matches the
    // interior's mean spacing √(π/N).
    auto ring = static_cast<std::size_t>(std::lround(2 * pi * std::sqrt(double(spec.n) / pi)));
    ring = std::clamp<std::size_t>(ring, 3, spec.n);
    for (std::size_t k = 0; k < ring; ++k) {
      const double t = 2 * pi * double(k) / double(ring);
      pts.emplace_back(std::cos(t), std::sin(t), 0.0);
    }
    // "Inside" is inside the sampled boundary: a point in a sliver between a
    // chord and the arc would become a fixed hull vertex with a flat
    // triangle no optimiser may repair, so such points are redrawn.
    const double sector = 2 * pi / double(ring);
    auto insideRingPolygon = [&](const glm::dvec3& q) {
      const double theta = std::atan2(q.y, q.x);
      const double mid = (std::floor(theta / sector) + 0.5) * sector;
      return std::hypot(q.x, q.y) * std::cos(theta - mid) < std::cos(0.5 * sector) * (1.0 - 1e-9);
    };
    while (pts.size() < spec.n) {
      const glm::dvec3 q = insideDisk();
      if (insideRingPolygon(q))
        pts.push_back(q);
    }
  } else { // square: the boundary sampled evenly at the interior's spacing
    auto perSide = static_cast<std::size_t>(std::lround(std::sqrt(double(spec.n))));
    perSide = std::clamp<std::size_t>(perSide, 1, spec.n / 4 > 0 ? spec.n / 4 : 1);
    for (std::size_t side = 0; side < 4; ++side)
      for (std::size_t k = 0; k < perSide; ++k) {
        const double t = double(k) / double(perSide);
        switch (side) {
        case 0:
          pts.emplace_back(t, 0.0, 0.0);
          break;
        case 1:
          pts.emplace_back(1.0, t, 0.0);
          break;
        case 2:
          pts.emplace_back(1.0 - t, 1.0, 0.0);
          break;
        default:
          pts.emplace_back(0.0, 1.0 - t, 0.0);
          break;
        }
      }
    while (pts.size() < spec.n) {
      const double x = uniform(), y = uniform();
      if (x > 0.0 && y > 0.0)
        pts.emplace_back(x, y, 0.0);
    }
  }
  return pts;
}

} // namespace vdt
