#pragma once
// What one flip of the 3D Delaunay repair did to the mesh's energy: the
// hyperbolic energies (tet_energy.h, the per-tet term of MeshEnergy3) of the
// tets it made less those of the tets it replaced, at the positions of the
// moment. The repair's flips never touch ghost tets, so their gains add up
// to the repair's change of the mesh energy.
#include "core/tet/flip_mark3.h"
#include "core/tet/tet_flips.h"

#include <span>

namespace vdt {

// Called with the flip and its new tets as lawsonRepair3's observer hands
// them over (the new tets still live).
double flipEnergyGain(const TetComplex& mesh, const FaceFlip& flip, std::span<const TetId> created);

// The flip's mark for the window (flip_mark3.h) with its gain.
FlipMark3 flipMark3(const TetComplex& mesh, const FaceFlip& flip, std::span<const TetId> created);

} // namespace vdt
