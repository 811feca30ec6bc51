#pragma once
// The 2D optimisation worker: OptimizationWorker (optimization_worker.h)
// over the OpenMesh mesh, Optimizer2 and Snapshot2.
#include "core/tri/mesh2.h"
#include "optim/scheme/optimizer2.h"
#include "optim/worker/optimization_worker.h"
#include "optim/worker/snapshot2.h"

#include <atomic>

namespace vdt {

Snapshot2 makeSnapshot(const Optimizer2& optimizer, int iteration, const IterationRecord2& shown,
                       const std::atomic<bool>* cancel);
// The smallest interior angle, measured on the mesh in double precision
// (the snapshot's are floats), and the share of triangles below 10°.
HistoryRow historyRow(const IterationRecord2& record, const Optimizer2& optimizer, const Snapshot2* state);

using OptimizationWorker2 = OptimizationWorker<Optimizer2, Snapshot2>;

} // namespace vdt
