#pragma once
// What a tetrahedral mesh file must be beyond its syntax, checked once for
// every 3D reader (Medit, TetGen, Gmsh), as the 2D readers check theirs
// (mesh_io2.cpp: a repeated vertex, an orientation that disagrees, an edge
// with a third triangle): a complex of tets that the energies, the flips and
// the validator can take as it is.
#include "core/io/tet_orientation.h"
#include "core/tet/tet_mesh.h"

namespace vdt {

// For a mesh whose tets orientFromFile has given vdt's sign, throws
// InputError "WHERE: tetrahedron N ..." (N counted from 1, as orientFromFile
// does) for the first tet in file order that
//  - is flat: orient3d == 0 exactly (four coplanar or collinear vertices;
//    it has no circumsphere and no energy, and no flip or move repairs it);
//  - repeats an earlier tet (the same four vertices, in any order);
//  - is the third tet on one face (the mesh is not a manifold there);
//  - lies on the same side of a face as the other tet on it (they overlap).
// Vertex ids must index mesh.points, and no tet may use a vertex twice (the
// readers check both).
void checkTetComplex(const TetMesh& mesh, const TetLocator& where);

} // namespace vdt
