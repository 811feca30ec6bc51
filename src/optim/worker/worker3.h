#pragma once
// The 3D optimisation worker: OptimizationWorker (optimization_worker.h)
// over the tetrahedral complex, Optimizer3 and Snapshot3.
#include "core/tet/tet_complex.h"
#include "optim/scheme/optimizer3.h"
#include "optim/worker/optimization_worker.h"
#include "optim/worker/snapshot3.h"

#include <atomic>

namespace vdt {

Snapshot3 makeSnapshot(const Optimizer3& optimizer, int iteration, const IterationRecord3& shown,
                       const std::atomic<bool>* cancel);
// The min dihedral angle and the share of tets below 10° from the state's
// quality report (evaluated here when no snapshot was built).
HistoryRow historyRow(const IterationRecord3& record, const Optimizer3& optimizer, const Snapshot3* state);

using OptimizationWorker3 = OptimizationWorker<Optimizer3, Snapshot3>;

} // namespace vdt
