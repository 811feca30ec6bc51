#pragma once
// The Delaunay mesh of a scene (SPEC §2) in either dimension, for the
// optimiser tests.
#include "core/points/scenes.h"
#include "core/tet/delaunay3.h"
#include "core/tri/delaunay2.h"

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

inline vdt::TetComplex sceneMesh3(const std::string& domain, std::size_t n, std::uint64_t seed) {
  return vdt::delaunay3(vdt::makeScene({domain, n, seed})).mesh;
}

} // namespace vdt_test
