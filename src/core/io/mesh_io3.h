#pragma once
// 3D tetrahedral meshes as Medit .mesh, TetGen .node + .ele, Gmsh .msh
// (4.1 and 2.2, ASCII and binary) and legacy VTK .vtk (write only). Coordinates round-trip bit for bit: they
// are written in the shortest form that reads back to the same double.
#include "core/io/msh_options.h"
#include "core/tet/tet_mesh.h"

#include <string>
#include <utility>
#include <vector>

namespace vdt {

// Per-tet values written beside the mesh where the format has room for them
// (.vtk CELL_DATA, one SCALARS array each, e.g. "min_dihedral_deg",
// "energy_ratio"); .mesh and .ele ignore them. Each array has one finite value
// per tet; a name is non-empty and has no blanks or control characters.
struct TetFields {
  std::vector<std::pair<std::string, std::vector<double>>> cell;
};

// True for the extensions readMesh3/writeMesh3 know (.mesh, .ele, .msh,
// .vtk, any case). .vtk is write only. .msh is 2D as well (isMesh2Path).
bool isMesh3Path(const std::string& path);

// For callers that pick 2D or 3D by the file: isMesh3Path, except a .msh
// file that holds triangles and no tetrahedra (a 2D Gmsh mesh), which is
// read to find out. A .msh file that cannot be read counts as 3D, so that
// readMesh3 reports what is wrong with it.
bool isMesh3File(const std::string& path);

// Reads a tetrahedral mesh; the format follows the extension, case-insensitively.
//  .mesh  ASCII Medit (MeshVersionFormatted 1-4, Dimension 3): Vertices,
//         Tetrahedra (1-based; each reference becomes the tet's region) and
//         Triangles (faces/faceTag, the reference as the tag); other sections
//         (Edges, Corners, Ridges, Normals, ...) are skipped; keywords
//         case-insensitive, a keyword's number on its line or the next; '#'
//         comments; End optional.
//  .ele   TetGen: the tets, and the points from the .node file of the same
//         base name. Indices start at 0 or 1 as the .node file's first point
//         does; attributes and boundary markers are read and dropped, a
//         region attribute becomes the tet's region (whole numbers as they
//         are, other values numbered 1, 2, ... in order of first
//         appearance). 4-node tets only.
//  .msh   Gmsh 4.1 or 2.2, ASCII or binary (gmsh_msh.h): points are all the
//         nodes in $Nodes order, tets the type-4 elements; region holds each
//         tet's physical volume (0 for none; left empty when no tet has
//         one), faces/faceTag the triangles with their physical surfaces
//         (0 for none), names the $PhysicalNames of dimensions 2 and 3. Lines
//         and points are skipped; other element types are refused. A file
//         without tetrahedra is an InputError. Binary messages name the
//         element tag instead of a line.
// Vertices keep their file order. Tets are turned into vdt's orientation
// (tet_orientation.h): a file may hold them with positive volume (as Gmsh,
// TetGen and meshio write them) or all negative, and each tet's last two
// vertices are swapped where needed; a file whose tets disagree is an
// InputError naming the first one that does. Unused vertices are kept.
// `boundary` is left empty: the program recomputes the fixed vertices from
// the hull rather than trusting references, whose meaning differs between
// writers. region, faces and names are filled from .msh files only.
// Throws InputError "FILE:LINE: ..." for a malformed line (wrong number of
// fields, a field that is not a number, NaN or infinity, an index out of
// range, a tet that repeats a vertex, a count that disagrees with the body, a
// file that ends early), and for a 2D file, a file without tetrahedra, a
// binary or .vtk file, and for tets of both orientations.
TetMesh readMesh3(const std::string& path);

// Writes atomically (atomic_file.h) as ASCII; the format follows the extension:
//  .mesh  MeshVersionFormatted 2: Vertices (reference 1 for a boundary vertex
//         when mesh.boundary is filled, else 0), Triangles (mesh.faces with
//         their tags when given, else the boundary faces, those of exactly
//         one tet, oriented outwards where the tet is not flat, reference 1),
//         Tetrahedra (reference: the region, else 1).
//  .ele   base.node (1-based, a boundary-marker column when mesh.boundary is
//         filled) and base.ele (4 nodes per tet, the region as the region
//         attribute when there are regions). Both
//         are complete on disk before either is renamed; should the second
//         rename fail, the error says that the .node file was already replaced.
//  .vtk   legacy ASCII VTK 3.0 UNSTRUCTURED_GRID (cell type 10), CELL_DATA
//         from `fields`, POINT_DATA "boundary" when mesh.boundary is filled.
//  .msh   Gmsh as `msh` says (default 4.1 ASCII; binary is little-endian):
//         the tets with region as their physical volumes (no physical group
//         when region is empty or a tag is 0), faces/faceTag as physical
//         surfaces (without faces: the boundary faces, oriented outwards, as
//         physical surface 1), names as $PhysicalNames; 4.1 lists one entity
//         per tag in $Entities so that Gmsh and meshio see the groups. Read
//         back, the mesh is equal, coordinates bit for bit.
// Every format writes tets with the field's positive volume,
// det[b-a, c-a, d-a] >= 0 (tet_orientation.h's fileOrder), so a file read and
// written again keeps its vertex order.
// Throws InputError, before any file is touched, for an unknown extension, a
// non-finite coordinate, a tet index out of range, a boundary array or field
// of the wrong size, a bad field name or a non-finite field value; and for a
// failed write (then no temporary is left and no existing file is clobbered).
void writeMesh3(const std::string& path, const TetMesh& mesh, const TetFields* fields = nullptr,
                MshOptions msh = {});

} // namespace vdt
