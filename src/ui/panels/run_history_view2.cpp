#include "ui/panels/run_history_view2.h"

namespace vdt::ui {

void RunHistoryView2::clear() {
  last_.reset();
  current_ = {};
  initial_ = {};
  hasInitial_ = false;
  iterations_.clear();
  minAngleDeg_.clear();
  fracAngles50to70_.clear();
  ++version_;
}

bool RunHistoryView2::observe(const SnapshotPtr2& snapshot) {
  if (!snapshot || snapshot == last_)
    return false;
  const int it = snapshot->iteration;
  const bool restart = !last_ || it < last_->iteration || it == 0;
  if (!restart && it == last_->iteration) {
    // Same iteration republished (the worker's reset copy): refresh only.
    last_ = snapshot;
    current_ = computeMetrics2(*snapshot);
    ++version_;
    return true;
  }
  if (restart) {
    iterations_.clear();
    minAngleDeg_.clear();
    fracAngles50to70_.clear();
    hasInitial_ = false;
  }
  last_ = snapshot;
  current_ = computeMetrics2(*snapshot);
  if (it == 0) {
    initial_ = current_;
    hasInitial_ = true;
  } else if (!hasInitial_ && snapshot->initial) {
    // The run was ahead of the first frame: iteration 0 comes with the snapshot.
    initial_ = computeMetrics2(*snapshot->initial);
    hasInitial_ = true;
  }
  iterations_.push_back(double(it));
  minAngleDeg_.push_back(current_.angleMinDeg);
  fracAngles50to70_.push_back(current_.fracAngles50to70);
  ++version_;
  return true;
}

} // namespace vdt::ui
