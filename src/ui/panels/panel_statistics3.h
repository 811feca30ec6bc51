#pragma once
// The 3D statistics: size and quality of the current snapshot (its quality
// report), the cost and repairs of its iteration and of a vertex step.
#include "optim/scheme/run_history.h"
#include "optim/worker/snapshot3.h"

#include <cstddef>
#include <span>

namespace vdt::ui {

// Draws into the current window. `s` may be null (no scene yet, or one
// being built when hasScene); shownTets: what the view shows of its tets.
void drawStatisticsPanel3(const Snapshot3* s, bool hasScene, std::size_t shownTets,
                          std::span<const HistoryRow> history);

} // namespace vdt::ui
