#pragma once
// The 2D member of the snapshot family (snapshot.h) and its builder.
#include "core/tri/mesh2.h"
#include "core/tri/mesh_state2.h"
#include "optim/scheme/iteration_record.h"
#include "optim/scheme/run_history.h"
#include "optim/worker/snapshot.h"

#include <atomic>
#include <memory>

namespace vdt {

struct Snapshot2 : SnapshotOf<Snapshot2, MeshState2, IterationRecord2, VertexStep2> {
  // The mesh as it is: positions, triangles and fixed flags copied and the
  // per-triangle quantities computed; the flips shown are shown.flippedEdges
  // (mesh edge indices, translated to vertex pairs as the edges now stand).
  // The run's fields other than iteration and energy are left for the
  // worker. Quick enough not to need the cancel flag.
  static Snapshot2 of(const Mesh2& mesh, int iteration, double energy, const IterationRecord2& shown = {},
                      const std::atomic<bool>* cancel = nullptr);
  // The history row of the iteration that left `mesh` as it is: the smallest
  // interior angle measured on the mesh in double precision (a snapshot's
  // are floats) and the share of triangles below 10°.
  static HistoryRow historyRow(const IterationRecord2& record, const Mesh2& mesh, const Snapshot2* state);
};

using SnapshotPtr2 = std::shared_ptr<const Snapshot2>;

} // namespace vdt
