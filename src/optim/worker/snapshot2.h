#pragma once
// The 2D member of the snapshot family (snapshot.h) and its mesh state's
// builder.
#include "core/tri/mesh2.h"
#include "core/tri/mesh_state2.h"
#include "optim/scheme/iteration_record.h"
#include "optim/worker/snapshot.h"

#include <memory>
#include <vector>

namespace vdt {

struct Snapshot2 : SnapshotOf<Snapshot2, MeshState2, IterationRecord2, VertexStep2> {};

using SnapshotPtr2 = std::shared_ptr<const Snapshot2>;

// A snapshot of the mesh as it is: positions, triangles and fixed flags
// copied and the per-triangle quantities computed; flippedEdges are mesh
// edge indices (translated to vertex pairs after the flips, as they now
// stand). The run's fields other than iteration and energy are left for the
// worker.
Snapshot2 makeSnapshot2(const Mesh2& mesh, int iteration, double energy,
                        const std::vector<int>& flippedEdges = {});

} // namespace vdt
