#pragma once
// What the 2D panels remember of the run beyond the worker's history: the
// quantities of each snapshot they saw and the iteration-0 distributions the
// histograms overlay (from the snapshot's `initial` when no frame showed
// iteration 0). The min-angle plot takes the worker's history, which has
// every iteration.
#include "optim/worker/snapshot2.h"
#include "ui/panels/snapshot_metrics2.h"

#include <cstdint>
#include <vector>

namespace vdt::ui {

class RunHistoryView2 {
public:
  // Call once per frame with the newest snapshot (null is ignored). Records a
  // point when a snapshot of a later iteration appears; starts over when the
  // iteration goes back (reset) or a different iteration-0 snapshot appears
  // (a new scene). Snapshots published while the UI did not look are not
  // seen, so the points can skip iterations.
  // Returns whether `snapshot` was new, so callers can refresh caches.
  bool observe(const SnapshotPtr2& snapshot);

  void clear();

  // Metrics of the newest snapshot observed (empty before the first).
  const SnapshotMetrics2& current() const { return current_; }
  // Iteration 0 of the current run; hasInitial() is false when the UI missed
  // it (it joined the run later), then the histograms show no overlay.
  bool hasInitial() const { return hasInitial_; }
  const SnapshotMetrics2& initial() const { return initial_; }

  // One point per snapshot seen, in increasing iteration.
  const std::vector<double>& iterations() const { return iterations_; }
  const std::vector<double>& minAngleDeg() const { return minAngleDeg_; }
  const std::vector<double>& fracAngles50to70() const { return fracAngles50to70_; }
  // Changes whenever current() or initial() does: a key for caches.
  std::uint64_t version() const { return version_; }

private:
  SnapshotPtr2 last_; // kept, not just its address: a freed address can be reused
  SnapshotMetrics2 current_;
  SnapshotMetrics2 initial_;
  bool hasInitial_ = false;
  std::vector<double> iterations_, minAngleDeg_, fracAngles50to70_;
  std::uint64_t version_ = 0;
};

} // namespace vdt::ui
