#pragma once
// Private to the mesh_io3*.cpp files: one reader and one formatter per
// format; extension dispatch and the checks every writer needs live in
// mesh_io3.cpp. Formatters get a mesh that has passed those checks.
#include "core/io/mesh_io3.h"
#include "core/io/tet_orientation.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vdt::mesh_io3_detail {

// The faces used by exactly one tet, each oriented so that it appears
// counter-clockwise from outside its tet (by the exact orient3d; a flat tet's
// face keeps its order), in the order of their tets and, within a tet, of
// the opposite vertex.
std::vector<std::array<std::uint32_t, 3>> boundaryFaces(const TetMesh& mesh);

// A mesh as a reader found it, its tets still in the file's orientation,
// with where each tet is for messages about it.
struct TetFile {
  TetMesh mesh;
  std::vector<long> tetLine; // the line of each tet in the file
  // Where tet t is, when the reader says it otherwise than by tetLine (a
  // binary .msh file names element tags).
  TetLocator where;
};

TetFile readMedit(const std::string& path);
// Reads path (.ele) and its sibling .node.
TetFile readTetgen(const std::string& path);
// Gmsh .msh (gmsh_msh.h): region from the physical volumes, faces and
// faceTag from the triangles and their physical surfaces, names of
// dimensions 2 and 3.
TetFile readGmsh(const std::string& path);

std::string formatMedit(const TetMesh& mesh);
std::string formatVtk(const TetMesh& mesh, const TetFields* fields);
// Writes both files, path being the .ele one.
void writeTetgen(const std::string& path, const TetMesh& mesh);
// Checks the region, faces and names as well, then writes atomically.
void writeGmsh(const std::string& path, const TetMesh& mesh, MshOptions options);

// The .node file beside an .ele file: same base name, the extension's case
// following the .ele's ("a.ELE" -> "a.NODE").
std::string siblingNodePath(const std::string& elePath);

} // namespace vdt::mesh_io3_detail
