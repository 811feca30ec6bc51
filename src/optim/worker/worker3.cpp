#include "optim/worker/worker3.h"

#include "core/tet/mesh3_state.h"

#include "optim/worker/optimization_worker_impl.h"

namespace vdt {

template class OptimizationWorker<Optimizer3, Snapshot3>;

} // namespace vdt
