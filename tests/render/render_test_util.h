#pragma once
// Small meshes built by hand and pixel comparisons for the render tests.
#include "core/tet/tet_mesh.h"
#include "core/tri/mesh_state2.h"
#include "render/gl/image.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

namespace vdt::render::testing {

// The unit square split along its diagonal (0,0)-(1,1) into a lower-right
// triangle 0 (energy ratio lowValue) and an upper-left triangle 1
// (highValue); vertex 0 at (0,0) fixed. Offset moves the whole mesh.
inline MeshState2 twoTriangles(float lowValue = 0.85f, float highValue = 0.98f,
                               glm::dvec2 offset = {0.0, 0.0}) {
  MeshState2 s;
  s.positions = {offset + glm::dvec2(0, 0), offset + glm::dvec2(1, 0), offset + glm::dvec2(1, 1),
                 offset + glm::dvec2(0, 1)};
  s.triangles = {{0, 1, 2}, {0, 2, 3}};
  s.fixed = {1, 0, 0, 0};
  s.energyRatio = {lowValue, highValue};
  s.minAngleDeg = {45.0f, 45.0f};
  s.radiusRatio = {0.83f, 0.83f};
  s.iteration = 12;
  s.energy = 1833.3327;
  s.connectivityVersion = 1;
  s.positionsVersion = 1;
  return s;
}

// n^3 cubes of side 1/n, each split into the 6 tets around its main
// diagonal (Kuhn): a conforming mesh of the unit cube.
inline TetMesh cubeLattice(int n) {
  TetMesh m;
  auto id = [n](int i, int j, int k) { return static_cast<std::uint32_t>((k * (n + 1) + j) * (n + 1) + i); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        m.points.push_back(glm::dvec3(i, j, k) / static_cast<double>(n));
  const int order[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& axes : order) {
          int c[3] = {i, j, k};
          std::array<std::uint32_t, 4> t{id(i, j, k), 0, 0, 0};
          for (int s = 0; s < 3; ++s) {
            ++c[axes[s]];
            t[static_cast<std::size_t>(s + 1)] = id(c[0], c[1], c[2]);
          }
          m.tets.push_back(t);
        }
  return m;
}

inline std::array<int, 3> rgb(const std::array<std::uint8_t, 4>& p) {
  return {p[0], p[1], p[2]};
}
inline std::array<int, 3> rgb(const std::array<std::uint8_t, 3>& p) {
  return {p[0], p[1], p[2]};
}
inline std::array<int, 3> rgb(const glm::vec4& c) {
  return {static_cast<int>(std::lround(c.r * 255.0f)), static_cast<int>(std::lround(c.g * 255.0f)),
          static_cast<int>(std::lround(c.b * 255.0f))};
}

inline int maxDifference(const std::array<int, 3>& a, const std::array<int, 3>& b) {
  int d = 0;
  for (int i = 0; i < 3; ++i)
    d = std::max(d, std::abs(a[static_cast<std::size_t>(i)] - b[static_cast<std::size_t>(i)]));
  return d;
}

inline std::string show(const std::array<int, 3>& c) {
  std::ostringstream out;
  out << "(" << c[0] << ", " << c[1] << ", " << c[2] << ")";
  return out.str();
}

// The pixel containing picture point p (pixel coordinates, y down).
inline std::array<int, 3> pixelAt(const Image& image, glm::dvec2 p) {
  return rgb(image.pixel(static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y))));
}

// Relative luminance Y of an sRGB colour in 0..255 (monotone in CIE L*).
inline double luminance(const std::array<int, 3>& c) {
  auto lin = [](int v) {
    const double x = v / 255.0;
    return x <= 0.04045 ? x / 12.92 : std::pow((x + 0.055) / 1.055, 2.4);
  };
  return 0.2126 * lin(c[0]) + 0.7152 * lin(c[1]) + 0.0722 * lin(c[2]);
}

} // namespace vdt::render::testing
