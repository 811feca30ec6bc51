#pragma once
// The field's tet orientation and vdt's, converted in one place. Gmsh,
// TetGen, Medit (as Gmsh, mmg and TetGen write it), VTK and meshio store a
// tet (a, b, c, d) with positive volume, det[b-a, c-a, d-a] > 0. vdt's
// complex, energies and quality measures use Shewchuk's orient3d(a, b, c, d)
// > 0, which is the opposite sign. So every reader turns a file's tets into
// vdt's sign and every writer turns them back, both by swapping the last two
// vertices: a file read and written again keeps its vertex order.
#include "core/tet/tet_mesh.h"

#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <string>

namespace vdt {

// The tet as a file holds it: with det[b-a, c-a, d-a] >= 0. A tet of vdt's
// sign (orient3d > 0) or a flat one has its last two vertices swapped; a tet
// that already has the field's sign is kept as it is, so a writer never
// writes a negative volume.
std::array<std::uint32_t, 4> fileOrder(std::span<const glm::dvec3> points, std::array<std::uint32_t, 4> tet);

// Where tet t of a file is, as a message prefix: "FILE:LINE" or "FILE:
// element 17".
using TetLocator = std::function<std::string(std::size_t t)>;

// Gives every tet of a file vdt's sign. A file may hold its tets with either
// sign, all the same: the first tet that is not flat decides, and when it has
// the field's sign (as files written by Gmsh and TetGen do) every tet has its
// last two vertices swapped. Flat tets are kept (evaluate3 counts them).
// Throws InputError "WHERE: tetrahedron N has negative volume (det[b-a, c-a,
// d-a] < 0) but the file's first tetrahedron, N0 at WHERE0, has positive
// volume; a mesh's tetrahedra must all have one orientation" for the first
// tet whose sign disagrees. Vertex ids must index mesh.points.
void orientFromFile(TetMesh& mesh, const TetLocator& where);

} // namespace vdt
