#pragma once
// Private to the mesh_io2*.cpp files: each format parser only tokenises its
// file into a RawMesh, so that index checks, the half-edge build and their
// messages are written once, in mesh_io2.cpp.
#include "core/io/msh_options.h"
#include "core/tri/mesh2.h"

#include <OpenMesh/Core/Geometry/VectorT.hh>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vdt::mesh_io2_detail {

// Indices are 0-based but unchecked; lines are for messages (0 in binary data).
struct RawMesh {
  std::vector<OpenMesh::Vec3d> points;
  std::vector<long> pointLines;
  std::vector<std::array<long, 3>> triangles;
  std::vector<long> triangleLines;
  // Each triangle's region (a Gmsh physical surface), or empty: the edges
  // between two regions become constraints, kept like the boundary.
  std::vector<std::int32_t> triangleRegion;
};

// Throws for a face that is not a triangle; in one place so that every format
// words it the same way.
void addTriangle(RawMesh& raw, const std::vector<long>& face, const std::string& file, long line);

RawMesh parseOff(const std::string& data, const std::string& file);
RawMesh parseObj(const std::string& data, const std::string& file);
RawMesh parsePly(const std::string& data, const std::string& file);
// Reads the file itself (gmsh_msh.h): the triangles; lines and points are
// skipped, a file with tetrahedra is refused.
RawMesh parseMsh(const std::string& path);

// The mesh as .msh bytes: index maps a vertex's idx() to its number in the
// file (deleted vertices skipped); triangles, and the boundary as lines.
std::string formatMsh(const Mesh2& mesh, const std::vector<long>& index, MshOptions options);

} // namespace vdt::mesh_io2_detail
