#include "scenes.h"

#include "errors.h"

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

std::vector<glm::dvec3> makeScene(const SceneSpec& spec) {
  if (sceneDimension(spec.domain) == 3)
    throw NotImplementedError("3D domain '" + spec.domain +
                              "' is not available yet: 3D meshing is still being built");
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
