#pragma once
// The 3D optimisation worker: OptimizationWorker (optimization_worker.h)
// over the tetrahedral complex, Optimizer3 and Snapshot3.
#include "optim/scheme/optimizer3.h"
#include "optim/worker/optimization_worker.h"
#include "optim/worker/snapshot3.h"

namespace vdt {

using OptimizationWorker3 = OptimizationWorker<Optimizer3, Snapshot3>;

} // namespace vdt
