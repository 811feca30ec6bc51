#pragma once
// A tetrahedral mesh as plain arrays ("soup"): what files hold, what quality
// measures and renderers read. The optimiser's connectivity lives in
// TetComplex (tet_complex.h); TetComplex::finiteTets() gives this form and
// TetComplex::fromTets() builds the complex back from it.
#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace vdt {

// A named physical group (Gmsh's $PhysicalNames): dim 2 names a tag of
// TetMesh::faceTag, dim 3 one of TetMesh::region.
struct PhysicalName {
  int dim = 3;
  std::int32_t tag = 0;
  std::string name;
  bool operator==(const PhysicalName&) const = default;
};

struct TetMesh {
  std::vector<glm::dvec3> points;
  // 0-based vertex ids, in vdt's orientation: orient3d(a, b, c, d) > 0
  // (Shewchuk's sign, negative volume in the field's; files are converted
  // by core/io/tet_orientation.h).
  std::vector<std::array<std::uint32_t, 4>> tets;
  // Optional per-vertex flag (same size as points, or empty): 1 = a vertex
  // on the boundary (TetComplex::toTetMesh: on the hull). Files that carry
  // it (Medit references) fill it.
  std::vector<std::uint8_t> boundary;
  // Optional per-tet region tag (same size as tets, or empty): a Gmsh
  // physical volume, a Medit tetrahedron reference, a TetGen region
  // attribute. Tets of different regions meet at an interface.
  std::vector<std::int32_t> region;
  // Optional triangles the file lists beside its tets, each with a tag (a
  // Gmsh physical surface, a Medit triangle reference): the boundary and
  // interface surfaces as the file names them, 0-based vertex ids in the
  // file's order. faceTag has one tag per face.
  std::vector<std::array<std::uint32_t, 3>> faces;
  std::vector<std::int32_t> faceTag;
  std::vector<PhysicalName> names;
};

// For each tet of a TetMesh, the index of the tet across the face opposite
// each of its vertices; -1 where there is none (the mesh boundary, or a face
// that more than two tets share in a broken mesh).
using TetNeighbours = std::vector<std::array<std::int32_t, 4>>;

} // namespace vdt
