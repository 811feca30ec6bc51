#include "optim/worker/worker3.h"

#include "optim/report/evaluate3.h"
#include "optim/worker/optimization_worker_impl.h"

namespace vdt {

Snapshot3 makeSnapshot(const Optimizer3& optimizer, int iteration, const IterationRecord3&,
                       const std::atomic<bool>* cancel) {
  return makeSnapshot3(optimizer.mesh(), iteration, optimizer.energy(), cancel);
}

HistoryRow historyRow(const IterationRecord3& record, const Optimizer3& optimizer, const Snapshot3* state) {
  HistoryRow row = vdt::historyRow(record, record.stuckRepairs);
  const Quality3 q = state ? state->quality : evaluate3(optimizer.mesh());
  row.minAngleDeg = q.dihedralMinDeg;
  row.fracMinAngleLt10 = q.fracMinDihedralLt10;
  return row;
}

template class OptimizationWorker<Optimizer3, Snapshot3>;

} // namespace vdt
