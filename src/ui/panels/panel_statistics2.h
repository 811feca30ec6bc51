#pragma once
// The 2D statistics: size and quality of the current snapshot, and the cost
// of its iteration.
#include "optim/scheme/run_history.h"
#include "optim/worker/snapshot2.h"
#include "ui/panels/snapshot_metrics2.h"

#include <span>

namespace vdt::ui {

// Draws into the current window. `s` may be null (no scene yet).
void drawStatisticsPanel2(const Snapshot2* s, const SnapshotMetrics2& m, std::span<const HistoryRow> history);

} // namespace vdt::ui
