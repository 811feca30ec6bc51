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

// The scene's points (z = 0 in 2D). 3D: `cube` is N uniform points in
// [0,1)^3; `cube-shell` is the unit cube's surface grid with k points per edge
// (k = max(2, round(cbrt(N))), lowered at small N so that one point is left
// inside), grid points first, then uniform points strictly inside (0,1)^3, N
// in all. Throws InputError for an unknown domain or too few points for the
// domain (3 in 2D, 4 in 3D, 9 for cube-shell).
std::vector<glm::dvec3> makeScene(const SceneSpec& spec);

} // namespace vdt
