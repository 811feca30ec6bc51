#pragma once
// The 3D statistics: size and quality of the current snapshot (its quality
// report), the cost and repairs of its iteration and of a vertex step.
#include "optim/scheme/run_history.h"
#include "optim/worker/snapshot3.h"
#include "ui/panels/panel_statistics.h"

#include <cstddef>
#include <span>

namespace vdt::ui {

// The statistics rows of a snapshot (panel_statistics.h); shownTets: what
// the view shows of its tets.
StatisticsRows statisticsRows3(const Snapshot3& s, std::size_t shownTets,
                               std::span<const HistoryRow> history);

} // namespace vdt::ui
