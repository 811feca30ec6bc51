#pragma once
// 2D triangle meshes as .off, .obj, .ply and Gmsh .msh. Coordinates round-trip bit for
// bit. Not through OpenMesh IO: in OpenMesh 9.0 those readers and writers
// round every coordinate to float (see mesh_io2.cpp); OpenMesh only builds
// the half-edge structure.
#include "core/io/msh_options.h"
#include "core/tri/mesh2.h"
#include <string>

namespace vdt {

// Reads a triangle mesh (extension case-insensitive). Accepted: ASCII OFF
// ([ST][C][N]OFF, extra vertex/face data ignored), OBJ (v/vt/vn face
// references, negative indices; other statements ignored), PLY in ASCII or
// binary of either byte order (other properties and elements ignored), Gmsh
// .msh 4.1 or 2.2 in ASCII or binary (gmsh_msh.h: the triangles; lines and
// points skipped; physical groups are not kept, Mesh2 has no face tags).
// Vertices keep their file order and index; unused vertices are kept.
// Triangles come out counter-clockwise, whatever the file's orientation:
// the file's first triangle that is not degenerate (exact orient2d)
// decides, and when it is clockwise every triangle is reversed (its last
// two vertices swapped). A triangle of the other orientation is an
// InputError "FILE:LINE: triangle N is clockwise but the file's first
// triangle, N0 at FILE:LINE0, is counter-clockwise; ..."; degenerate
// triangles do not count, and are reversed with the others.
// Throws InputError naming the file (and the line where there is one) when it
// cannot be read or parsed, has a face that is not a triangle (polygons are
// rejected, not triangulated), a face OpenMesh cannot add (non-manifold edge,
// orientation inconsistent with its neighbours), a repeated or out-of-range
// vertex index, no faces, a non-finite coordinate, or a vertex with z != 0,
// a .msh file with tetrahedra. Binary OFF is rejected.
Mesh2 readMesh2(const std::string& path);

// Writes atomically (see atomic_file.h) as ASCII (.msh: as `msh` says,
// default 4.1 ASCII: the triangles and the boundary edges as lines, no
// physical groups); the format follows the extension, case-insensitively. Coordinates are written in the
// shortest form that reads back to the same double (PLY declares them double). Elements marked deleted are
// skipped and the vertices renumbered. Throws InputError for an unknown extension, a non-finite coordinate or
// a failed write.
void writeMesh2(const std::string& path, const Mesh2& mesh, MshOptions msh = {});

// True for the extensions readMesh2/writeMesh2 accept (.off, .obj, .ply,
// .msh, any case). .msh is 3D as well (isMesh3Path).
bool isMesh2Path(const std::string& path);

} // namespace vdt
