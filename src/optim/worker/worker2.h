#pragma once
// The 2D optimisation worker: OptimizationWorker (optimization_worker.h)
// over the OpenMesh mesh, Optimizer2 and Snapshot2.
#include "optim/scheme/optimizer2.h"
#include "optim/worker/optimization_worker.h"
#include "optim/worker/snapshot2.h"

namespace vdt {

using OptimizationWorker2 = OptimizationWorker<Optimizer2, Snapshot2>;

} // namespace vdt
