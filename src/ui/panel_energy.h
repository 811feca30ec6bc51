#pragma once
// Energy against iteration (the worker's history plus iteration 0), as is
// or as the deficit to the best energy on a log scale, and the minimum angle
// of each snapshot the UI saw.
#include "core/snapshot2d.h"
#include "optim/worker2d.h"
#include "run_history_view.h"

#include <span>

namespace vdt::ui {

struct EnergyPanelState {
  bool logDeficit = false; // plot E_best − E_k on a log axis
  bool showMinAngle = true;
};

// The energy curve: (0, initialEnergy) then one point per history row.
// With `deficit`, E_best − E_k for E_best the largest energy of the run
// (the optimum as far as it is known); the zero at E_best itself and any
// other non-positive value have no place on the log axis and are dropped by
// the plot.
void energySeries(const WorkerStatus2& status, std::span<const IterationSummary2> history, bool deficit,
                  std::vector<double>& x, std::vector<double>& y);

// Draws into the current window, filling its remaining height.
void drawEnergyPanel(const WorkerStatus2& status, std::span<const IterationSummary2> history,
                     const RunHistoryView& run, const Snapshot2* current, EnergyPanelState& state);

} // namespace vdt::ui
