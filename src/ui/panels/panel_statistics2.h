#pragma once
// The 2D statistics: size and quality of the current snapshot, and the cost
// of its iteration.
#include "optim/scheme/run_history.h"
#include "optim/worker/snapshot2.h"
#include "ui/panels/panel_statistics.h"
#include "ui/panels/snapshot_metrics2.h"

#include <span>

namespace vdt::ui {

// The statistics rows of a snapshot (panel_statistics.h).
StatisticsRows statisticsRows2(const Snapshot2& s, const SnapshotMetrics2& m,
                               std::span<const HistoryRow> history);

} // namespace vdt::ui
