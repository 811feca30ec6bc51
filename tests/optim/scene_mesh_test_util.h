#pragma once
// The Delaunay mesh of a scene (SPEC §2) in either dimension, for the
// optimiser tests.
#include "core/points/scenes.h"
#include "core/tet/delaunay3.h"
#include "core/tri/delaunay2.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vdt_test {

inline vdt::Mesh2 sceneMesh2(const std::string& domain, std::size_t n, std::uint64_t seed) {
  std::vector<glm::dvec2> p;
  for (const auto& q : vdt::makeScene({domain, n, seed}))
    p.emplace_back(q.x, q.y);
  return vdt::delaunay2(p).mesh;
}

// The area a 2D mesh covers (Σ signed triangle areas).
inline double meshArea(const vdt::Mesh2& mesh) {
  double a = 0.0;
  for (auto f : mesh.faces()) {
    std::array<glm::dvec2, 3> p;
    int k = 0;
    for (auto v : mesh.fv_range(f))
      p[std::size_t(k++)] = vdt::pos2(mesh, v);
    a += 0.5 * ((p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[1].y - p[0].y) * (p[2].x - p[0].x));
  }
  return a;
}

inline vdt::TetComplex sceneMesh3(const std::string& domain, std::size_t n, std::uint64_t seed) {
  return vdt::delaunay3(vdt::makeScene({domain, n, seed})).mesh;
}

} // namespace vdt_test
