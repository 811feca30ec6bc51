#pragma once
// A tetrahedral mesh as plain arrays ("soup"): what files hold, what quality
// measures and renderers read. The optimiser's connectivity lives in
// TetComplex (tet_complex.h); TetComplex::finiteTets() gives this form and
// TetComplex::fromTets() builds the complex back from it.
#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace vdt {

struct TetMesh {
  std::vector<glm::dvec3> points;
  std::vector<std::array<std::uint32_t, 4>> tets; // 0-based vertex ids
  // Optional per-vertex flag (same size as points, or empty): 1 = a vertex
  // on the boundary (TetComplex::toTetMesh: on the hull). Files that carry
  // it (Medit references) fill it.
  std::vector<std::uint8_t> boundary;
};

// For each tet of a TetMesh, the index of the tet across the face opposite
// each of its vertices; -1 where there is none (the mesh boundary, or a face
// that more than two tets share in a broken mesh).
using TetNeighbours = std::vector<std::array<std::int32_t, 4>>;

} // namespace vdt
