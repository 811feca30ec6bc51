#pragma once
// Shared by the tet energy tests: the tet type, random and thin tet shapes,
// and short forms of the energy and its gradient.
#include "optim/energy/tet_energy.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

namespace vdt::tet_energy_testing {

using V3 = glm::dvec3;
inline constexpr double kPi = std::numbers::pi;

inline std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", x);
  return buf;
}

using Tet = std::array<V3, 4>;

// ---------------------------------------------------------------------------------------------------
// Random shapes.

inline V3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return glm::normalize(V3(g(rng), g(rng), g(rng)));
}

// A random rotation (from a random unit quaternion).
struct Rotation {
  V3 c0, c1, c2;
  V3 operator()(const V3& v) const { return v.x * c0 + v.y * c1 + v.z * c2; }
};
inline Rotation randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  double w = g(rng), x = g(rng), y = g(rng), z = g(rng);
  const double s = 1 / std::sqrt(w * w + x * x + y * y + z * z);
  w *= s, x *= s, y *= s, z *= s;
  return {V3(1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)),
          V3(2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)),
          V3(2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y))};
}

inline double maxEdge(const Tet& t) {
  double m = 0;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b)
      m = std::max(m, glm::length(t[static_cast<std::size_t>(b)] - t[static_cast<std::size_t>(a)]));
  return m;
}

// 6√2·V / l_rms³: 1 for the regular tet, → 0 for flat ones.
inline double volumeLength(const Tet& t) {
  const double v = std::abs(glm::dot(t[1] - t[0], glm::cross(t[2] - t[0], t[3] - t[0]))) / 6;
  double s = 0;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b)
      s += glm::dot(t[static_cast<std::size_t>(b)] - t[static_cast<std::size_t>(a)],
                    t[static_cast<std::size_t>(b)] - t[static_cast<std::size_t>(a)]);
  const double lrms = std::sqrt(s / 6);
  return 6 * std::sqrt(2.0) * v / (lrms * lrms * lrms);
}

inline Tet randomTet(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (;;) {
    Tet t;
    for (auto& p : t)
      p = V3(u(rng), u(rng), u(rng));
    if (volumeLength(t) > 0.1)
      return t;
  }
}

enum class Thin { Sliver, ShortEdge, Needle, TwoShortEdges, Cap, Wedge, Count };
inline const char* thinName(Thin k) {
  static const char* names[] = {"sliver", "short edge", "needle", "two short edges", "cap", "wedge"};
  return names[static_cast<int>(k)];
}

// Thin tets of relative thickness ~eps, in random position, size, orientation and vertex order.
inline Tet thinTet(std::mt19937_64& rng, Thin kind, double eps) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto r = [&](double a, double b) { return a + (b - a) * (u(rng) + 1) / 2; };
  Tet t;
  switch (kind) {
  case Thin::Sliver: { // four points near a circle, alternately just above and below its plane
    const double t0 = r(0, 2 * kPi);
    for (int k = 0; k < 4; ++k) {
      const double a = t0 + k * kPi / 2 + r(-0.3, 0.3);
      t[static_cast<std::size_t>(k)] = V3(std::cos(a), std::sin(a), (k % 2 ? -eps : eps) * r(0.5, 1.5));
    }
    break;
  }
  case Thin::ShortEdge: // two vertices eps apart
    t = {V3(0, 0, 0), eps * V3(r(0.5, 1.5), r(-0.5, 0.5), r(-0.5, 0.5)),
         V3(r(0.3, 1), r(0.5, 1), r(-0.2, 0.2)), V3(r(-0.3, 0.3), r(-0.5, 0.5), r(0.5, 1))};
    break;
  case Thin::Needle: // three vertices within eps of each other, the fourth far away
    t = {V3(0, 0, 0), V3(1, 0, 0) + eps * V3(u(rng), u(rng), u(rng)),
         V3(1, 0, 0) + eps * V3(u(rng), u(rng), u(rng)), V3(1, 0, 0) + eps * V3(u(rng), u(rng), u(rng))};
    break;
  case Thin::TwoShortEdges: { // two opposite edges of length eps, far apart
    const V3 far(r(0.8, 1.2), r(-0.3, 0.3), r(-0.3, 0.3));
    t = {V3(0, 0, 0), eps * V3(u(rng), u(rng), u(rng)), far, far + eps * V3(u(rng), u(rng), u(rng))};
    break;
  }
  case Thin::Cap: // a vertex just above the interior of the opposite face
    t = {V3(1, 0, 0), V3(-0.5, 0.87, 0), V3(-0.5, -0.87, 0),
         V3(r(-0.3, 0.3), r(-0.3, 0.3), eps * r(0.5, 1.5))};
    break;
  default: // wedge: a vertex just above the plane of the other three, outside their triangle
    t = {V3(0, 0, 0), V3(1, 0, 0), V3(r(0.2, 0.8), r(0.3, 1), 0),
         V3(r(-0.5, 1.5), r(-1.5, -0.2), eps * r(0.5, 1.5))};
    break;
  }
  const Rotation rot = randomRotation(rng);
  const double s = std::pow(10.0, 2 * u(rng));
  const V3 shift(u(rng), u(rng), u(rng));
  for (auto& p : t)
    p = s * (rot(p) + shift);
  std::shuffle(t.begin(), t.end(), rng);
  return t;
}

inline double maxNorm(const std::array<V3, 4>& g) {
  double m = 0;
  for (const auto& v : g)
    m = std::max(m, glm::length(v));
  return m;
}

inline vdt::TetEnergyGradient grad(const Tet& t) {
  return vdt::tetEnergyGradient(t[0], t[1], t[2], t[3]);
}
inline double energy(const Tet& t) {
  return vdt::tetEnergy(t[0], t[1], t[2], t[3]);
}
} // namespace vdt::tet_energy_testing
