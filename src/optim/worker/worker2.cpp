#include "optim/worker/worker2.h"

#include "core/tri/mesh2_state.h"

#include "optim/worker/optimization_worker_impl.h"

namespace vdt {

template class OptimizationWorker<Optimizer2, Snapshot2>;

} // namespace vdt
