#pragma once
// Energy against iteration (the worker's history plus iteration 0), as is
// or as the deficit to the best energy on a log scale, and the minimum angle
// of each snapshot the UI saw. The series and the energy plot are shared
// with the 3D panels.
#include "optim/worker/snapshot2.h"
#include "optim/worker/worker2.h"
#include "ui/panels/run_history_view.h"
#include "ui/widgets/plot_widget.h"

#include <span>
#include <vector>

namespace vdt::ui {

struct EnergyPanelState2 {
  bool logDeficit = false; // plot E_best − E_k on a log axis
  bool showMinAngle = true;
};

// The energy curve: (0, initialEnergy) then one point per history row.
// With `deficit`, E_best − E_k for E_best the largest energy of the run
// (the optimum as far as it is known); the zero at E_best itself and any
// other non-positive value have no place on the log axis and are dropped by
// the plot.
void energySeries2(const WorkerStatus& status, std::span<const HistoryRow> history, bool deficit,
                   std::vector<double>& x, std::vector<double>& y);

// Draws into the current window, filling its remaining height.
void drawEnergyPanel2(const WorkerStatus& status, std::span<const HistoryRow> history,
                      const RunHistoryView& run, const Snapshot2* current, EnergyPanelState2& state);

// --- Shared pieces ------------------------------------------------------------

// A quantity against iteration: (0, initial), then (row.iteration,
// value(row)) per history row of either worker; empty without a scene.
template <class Row, class Value>
void iterationSeries(bool hasScene, double initial, std::span<const Row> history, Value value,
                     std::vector<double>& x, std::vector<double>& y) {
  x.clear();
  y.clear();
  if (!hasScene)
    return;
  x.push_back(0.0);
  y.push_back(initial);
  for (const Row& row : history) {
    x.push_back(double(row.iteration));
    y.push_back(value(row));
  }
}

// y replaced by max(y) − y (empty stays empty).
void toDeficit(std::vector<double>& y);

// The energy plot of energySeries2' x and y (kept alive by the caller), with
// a marker at the snapshot shown (none when `hasCurrent` is false).
LinePlot energyPlot(const std::vector<double>& x, const std::vector<double>& y, bool deficit,
                    double initialEnergy, bool hasCurrent, int currentIteration, double currentEnergy);

} // namespace vdt::ui
