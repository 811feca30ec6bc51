#pragma once
// --polish in 3D (issue 12): a last pass that gives up the Delaunay property
// to raise the worst tets, in the spirit of Stellar (Klingner & Shewchuk) and
// Gmsh's optimiser. The quality is a tet's smallest dihedral sine, small
// for angles near 0° and near 180° alike. Worst first, each tet with a
// dihedral angle outside [target, 180° − target] gets, in turn:
//   - flips of its faces (2-3, or the 3-2 / 4-4 its configuration allows),
//     kept when every tet the flip makes has a larger smallest dihedral
//     sine than the smaller of the two tets on the face;
//   - moves of its free vertices (towards the centroid of the link, and
//     along the numerical gradient of the worst sine of the vertex's star),
//     kept when the star's smallest sine rises, no more of its tets are
//     outside the target than before, and no tet inverts (exact).
// A change is kept only when its new tets also stay within the dihedral
// extremes the mesh had when the polish began, so neither the smallest nor
// the largest dihedral angle ever gets worse (every change replaces a set of
// tets by better ones: the minimum over the mesh cannot fall). Boundary,
// region interfaces and fixed vertices are the flips' and the mesh's
// constraints, as in the repair. The mesh stays valid, not Delaunay.
#include "core/tet/tet_complex.h"

#include <atomic>
#include <cstddef>

namespace vdt {

struct PolishOptions3 {
  double targetDeg = 30.0; // tets with a dihedral angle below it or above 180° minus it are worked on
  int rounds = 10;         // passes over them, while a pass changes something
};

struct PolishReport3 {
  double minDihedralBefore = 0.0, maxDihedralBefore = 0.0;
  double minDihedralAfter = 0.0, maxDihedralAfter = 0.0;
  std::size_t belowTargetBefore = 0, belowTargetAfter = 0; // tets outside [target, 180° − target]
  std::size_t flips = 0, moves = 0;
  int rounds = 0;
  double seconds = 0.0;
};

PolishReport3 polish3(TetComplex& mesh, const PolishOptions3& options = {},
                      const std::atomic<bool>* cancel = nullptr);

} // namespace vdt
