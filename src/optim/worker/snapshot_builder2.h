#pragma once
// Fills a Snapshot2 from a mesh: the copy the worker publishes.
#include "core/tri/mesh2.h"
#include "core/tri/snapshot2.h"

namespace vdt {

// Copies positions, triangles and fixed flags and computes the per-triangle
// quantities. flippedEdges are mesh edge indices of the last iteration
// (translated to vertex pairs after the flips, as they now stand).
Snapshot2 makeSnapshot2(const Mesh2& mesh, int iteration, double energy,
                        const std::vector<int>& flippedEdges = {});

} // namespace vdt
