#pragma once
// Gmsh .msh files, formats 4.1 and 2.2, ASCII and binary, for both
// dimensions: one parser and one writer over a dimension-free structure;
// mesh_io2_msh.cpp and mesh_io3_gmsh.cpp adapt it to Mesh2 and TetMesh.
// Only what vdt meshes hold is kept: nodes, linear triangles (type 2) and
// tetrahedra (type 4) with their physical and elementary tags, and the
// physical names.
#include "core/io/msh_options.h"
#include "core/tet/tet_mesh.h"

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace vdt::gmsh {

// Elements of one kind, N nodes each, in file order.
template <std::size_t N> struct Simplices {
  std::vector<std::array<std::uint32_t, N>> nodes; // 0-based indices into MshFile::nodes
  std::vector<std::int32_t> physical;              // the physical tag, 0 for none
  std::vector<std::int32_t> entity;                // the elementary entity's tag
  // Where each element is, for messages: its line in an ASCII file, its
  // element tag in a binary one (see MshFile::locate).
  std::vector<long long> where;

  std::size_t size() const { return nodes.size(); }
};

struct MshFile {
  // Coordinates in $Nodes order; node tags (sparse, in any order) are mapped
  // to these indices.
  std::vector<glm::dvec3> nodes;
  std::vector<long long> nodeWhere; // line (ASCII) or node tag (binary)
  Simplices<3> triangles;
  Simplices<4> tets;
  std::vector<PhysicalName> names; // $PhysicalNames, all dimensions
  bool binary = false;

  // "FILE:LINE" for an ASCII file, "FILE: element TAG" for a binary one.
  std::string locate(const std::string& path, long long where) const;
};

// Reads a .msh file of format 2.2 (2.0 and 2.1 share its layout) or 4.1,
// ASCII or binary (native little-endian, as Gmsh writes it: the check
// integer must read 1, and 4.1's size_t is 8 bytes). The physical tag of an
// element is its first tag (2.2) or the first physical tag of its entity in
// $Entities (4.1); 0 when there is none. Sections other than $MeshFormat,
// $PhysicalNames, $Entities, $Nodes and $Elements are skipped ($NodeData,
// $Periodic, $PartitionedEntities, ...), as are points (type 15) and lines
// (type 1); parametric coordinates of 4.1 nodes are read and dropped.
// Throws InputError "FILE:LINE: message" (ASCII) or "FILE: SECTION[, element
// TAG]: message" (binary) for: another version or a big-endian file, an
// element type other than those (second-order elements, quadrangles,
// hexahedra, prisms, pyramids: only linear triangles and tetrahedra are
// read), an element that uses a node tag $Nodes does not define or a node
// twice, a node tag defined twice, a non-finite coordinate, a count that
// disagrees with its section's body, a missing $Nodes or $Elements section,
// and a file that ends early. Every binary read is bounds-checked.
MshFile readMsh(const std::string& path);

// Elements of one type (1 line, 2 triangle, 4 tetrahedron) to write, with
// one physical tag each (0 for none).
struct MshElementsOut {
  int type = 4;
  std::vector<std::uint32_t> nodes; // nodesPerElement(type) per element, 0-based
  std::vector<std::int32_t> physical;
};

struct MshOut {
  std::span<const glm::dvec3> nodes;
  std::vector<MshElementsOut> elements; // written in this order, element tags 1, 2, ...
  std::vector<PhysicalName> names;
};

// The file's bytes. Node tags are index + 1. Each element kind gets one
// elementary entity per physical tag (4.1: listed in $Entities with its
// bounding box and physical group, so that Gmsh and meshio see the groups);
// consecutive elements of one tag form one block, so a file read back keeps
// the element order. The caller has checked indices, tags (>= 0) and names
// (checkMshOut).
std::string formatMsh(const MshOut& mesh, MshOptions options);

// Throws InputError "cannot write PATH: ..." for a negative physical tag, a
// name with a double quote or a control character or a dimension outside
// 0..3, and for more elements than 2.2's 32-bit tags can number.
void checkMshOut(const std::string& path, const MshOut& mesh, MshOptions options);

int nodesPerElement(int type);

} // namespace vdt::gmsh
