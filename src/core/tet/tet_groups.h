#pragma once
// A file's physical groups carried over to a mesh made from it (the
// optimiser's result): the region tag of its tets, its tagged triangles and
// the groups' names, so that after.msh (or .mesh) has the groups of the
// file it came from.
#include "core/tet/tet_mesh.h"

#include <cstddef>

namespace vdt {

// Copies `file`'s names, gives every tet of `mesh` the file's first region
// tag when `mesh` has no regions of its own (TetComplex::toTetMesh gives
// them for a complex with regions), and keeps those of the file's tagged
// triangles that are
// faces of `mesh` (vertex ids are the file's, so a boundary kept in place
// keeps all its triangles). Returns the tagged triangles dropped because
// `mesh` no longer has them (an interior surface that flips removed).
std::size_t carryGroups(const TetMesh& file, TetMesh& mesh);

} // namespace vdt
