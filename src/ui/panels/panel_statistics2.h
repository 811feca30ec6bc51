#pragma once
// Size and quality of the current snapshot, and the cost of its iteration.
#include "optim/worker/snapshot2.h"
#include "optim/worker/worker2.h"
#include "ui/panels/snapshot_metrics2.h"

#include <span>

namespace vdt::ui {

// The history row of `iteration` (history rows are 1-based and in order),
// or null for iteration 0 or one the history does not hold.
const HistoryRow* historyRow(std::span<const HistoryRow> history, int iteration);

// Draws into the current window. `s` may be null (no scene yet).
void drawStatisticsPanel2(const Snapshot2* s, const SnapshotMetrics2& m, std::span<const HistoryRow> history);

} // namespace vdt::ui
