#pragma once
// The tets a flip of the Lawson repair replaced, rebuilt from the ones it
// made: a flip rewrites one region of 5 (2-3, 3-2) or 6 (4-4) vertices from
// one of its triangulations to another, so the new tets name the old ones.
// What measures a flip's effect (its energy change) after the old tets are
// gone, without the repair keeping copies of them.
#include "core/tet/flip_mark3.h"
#include "core/tet/tet_flips.h"

#include <array>
#include <span>

namespace vdt {

// Writes the replaced tets' vertex quadruples (orientation not kept: either
// sign) to `replaced` and returns how many: 2 for a 2-3, 3 for a 3-2, 4 for
// a 4-4, 0 for no flip. `created`: the tets the flip made, still live.
std::size_t tetsReplacedByFlip(const TetComplex& mesh, const FaceFlip& flip, std::span<const TetId> created,
                               std::array<std::array<VertexId, 4>, 4>& replaced);

// The edge that marks the flip in the window: the one a 2-3 or 4-4 made
// (the apexes, d and e), the one a 3-2 removed. The gain is left 0.
FlipMark3 flipMarkEdge(const FaceFlip& flip);

} // namespace vdt
