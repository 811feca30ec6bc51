#include "optim/worker/worker2.h"

#include "core/base/errors.h"
#include "core/tri/quality2.h"
#include "optim/worker/optimization_worker_impl.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

namespace vdt {

Snapshot2 makeSnapshot(const Optimizer2& optimizer, int iteration, const IterationRecord2& shown,
                       const std::atomic<bool>*) {
  return makeSnapshot2(optimizer.mesh(), iteration, optimizer.energy(), shown.flippedEdges);
}

HistoryRow historyRow(const IterationRecord2& record, const Optimizer2& optimizer, const Snapshot2*) {
  HistoryRow row = vdt::historyRow(record);
  const Mesh2& mesh = optimizer.mesh();
  double least = 180.0;
  std::size_t below10 = 0;
  for (auto f : mesh.faces()) {
    std::array<glm::dvec2, 3> p;
    std::size_t i = 0;
    for (auto v : mesh.fv_range(f))
      if (i < 3)
        p[i++] = pos2(mesh, v);
    const auto a = angles2(p[0], p[1], p[2]);
    const double smallest = std::min({a[0], a[1], a[2]}) * (180.0 / std::numbers::pi);
    least = std::min(least, smallest);
    below10 += smallest < 10.0 ? 1 : 0;
  }
  const std::size_t n = mesh.n_faces();
  row.minAngleDeg = n > 0 ? least : 0.0;
  row.fracMinAngleLt10 = n > 0 ? double(below10) / double(n) : 0.0;
  return row;
}

template class OptimizationWorker<Optimizer2, Snapshot2>;

} // namespace vdt
