#pragma once
// The built-in point sets of SPEC §2, reproducible from a seed.
#include <cstdint>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace vdt {

struct SceneSpec {
  std::string domain = "disk"; // disk, disk-ring, square (2D); cube, cube-shell (3D)
  std::size_t n = 1000;
  std::uint64_t seed = 1;
};

// Dimension of a domain name (2 or 3); throws InputError for an unknown name.
int sceneDimension(const std::string& domain);

// The scene's points (z = 0 in 2D). Throws InputError for an unknown domain, a
// 3D domain (not built yet), or too few points for the domain.
std::vector<glm::dvec3> makeScene(const SceneSpec& spec);

} // namespace vdt
