#pragma once
// The Kuhn (Freudenthal) triangulation of an n³ grid of unit cubes, shared by
// the 3D energy and evaluation tests: six tets per cube along its main
// diagonal, a conforming mesh whose cubes' eight corners are cospherical.
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

namespace vdt::testing {

// The (n+1)³ lattice points; (i, j, k) has index (i (n+1) + j)(n+1) + k.
inline std::vector<glm::dvec3> kuhnGridPoints(int n) {
  std::vector<glm::dvec3> pts;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k)
        pts.push_back(glm::dvec3(i, j, k));
  return pts;
}

// The six tets of each cube, cube by cube; half of them are negatively
// oriented (TetComplex::fromTets reorients them).
inline std::vector<std::array<std::uint32_t, 4>> kuhnGridTets(int n) {
  const int m = n + 1;
  auto id = [m](int i, int j, int k) { return std::uint32_t((i * m + j) * m + k); };
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  std::vector<std::array<std::uint32_t, 4>> tets;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        for (const auto& s : perms) {
          int c[3] = {i, j, k};
          std::array<std::uint32_t, 4> t;
          t[0] = id(c[0], c[1], c[2]);
          for (int step = 0; step < 3; ++step) {
            ++c[s[step]];
            t[std::size_t(step + 1)] = id(c[0], c[1], c[2]);
          }
          tets.push_back(t);
        }
  return tets;
}

// Moves the points strictly inside [0, n]³ by up to `jitter` along each axis,
// in point order (small enough jitter keeps every tet positive).
inline void jitterInterior(std::vector<glm::dvec3>& points, int n, double jitter, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  for (auto& p : points)
    if (p.x > 0 && p.y > 0 && p.z > 0 && p.x < n && p.y < n && p.z < n)
      p += glm::dvec3(u(rng), u(rng), u(rng));
}

} // namespace vdt::testing
