#pragma once
// The plots both dimensions draw from the worker's history: the energy
// against iteration (as is, or as the deficit to the best energy on a log
// scale) and the smallest angle against iteration (a triangle's angle in
// 2D, a tet's dihedral angle in 3D, or the share of elements below 10°);
// and the pieces of their histograms. Each dimension's columns are in
// panel_plots2.h and panel_plots3.h.
#include "core/base/state_stamp.h"
#include "optim/scheme/run_history.h"
#include "optim/worker/optimization_worker.h"
#include "ui/widgets/plot_widget.h"

#include <span>
#include <vector>

namespace vdt::ui {

// A quantity against iteration: (0, initial), then (row.iteration,
// value(row)) per history row; empty without a scene.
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

// The energy curve: (0, initialEnergy) then one point per history row.
// With `deficit`, E_best − E_k for E_best the largest energy of the run
// (the optimum as far as it is known); the zero at E_best itself and any
// other non-positive value have no place on the log axis and are dropped by
// the plot.
void energySeries(const WorkerStatus& status, std::span<const HistoryRow> history, bool deficit,
                  std::vector<double>& x, std::vector<double>& y);

// The smallest angle (or, with `fractionBelow10`, the percentage of
// elements whose smallest angle is below 10°) against iteration.
void minAngleSeries(const WorkerStatus& status, std::span<const HistoryRow> history, bool fractionBelow10,
                    std::vector<double>& x, std::vector<double>& y);

// The energy plot of energySeries' x and y (kept alive by the caller), with
// a marker at the snapshot shown (none when `hasCurrent` is false).
LinePlot energyPlot(const std::vector<double>& x, const std::vector<double>& y, bool deficit,
                    double initialEnergy, bool hasCurrent, int currentIteration, double currentEnergy);

// The split view's second run as the plots see it: its status and history,
// and the energies that name both runs' series ("hyperbolic", "odt").
struct BesideRun {
  const WorkerStatus* status = nullptr;
  std::span<const HistoryRow> history;
  const char* firstName = "";
  const char* name = "";
};

// The samples behind a plot of one or two runs (PlotSeries hold spans).
struct CurveData {
  std::vector<double> x[2], y[2];
};

// The energy plot (energyPlot) of the run, and with `beside` the second
// run's curve too, both named by their energies; `data` keeps the samples.
// Every energy's run records the hyperbolic energy of its mesh (the
// yardstick, scheme.h), so the two share one axis; the deficit is each
// run's to its own best.
LinePlot energyCurves(const WorkerStatus& status, std::span<const HistoryRow> history, bool deficit,
                      const StateStamp* current, const BesideRun* beside, CurveData& data);

struct PlotMarker {
  bool shown = false;
  double x = 0.0, y = 0.0;
};

// minAngleSeries as a plot, and with `beside` the second run's as well.
LinePlot minAngleCurves(const WorkerStatus& status, std::span<const HistoryRow> history, bool fractionBelow10,
                        const char* yLabel, const char* seriesLabel, PlotMarker marker,
                        const BesideRun* beside, CurveData& data);

// Two runs' distributions in one histogram: the first's as bars, the
// second's as the outline over them, each named by its energy.
Histogram besideHistogram(Histogram first, std::vector<std::size_t> secondCounts, const char* firstName,
                          const char* secondName);

// The height of one of `parts` plots stacked in what is left of the
// current cell (at least 80 pixels).
float plotHeight(int parts);

// Draws the energy plot, `height` high, marked at `current` (the snapshot
// shown; null: no marker).
void drawEnergyPlot(const WorkerStatus& status, std::span<const HistoryRow> history, bool deficit,
                    const StateStamp* current, float height, const BesideRun* beside = nullptr);

// Draws minAngleCurves as plot `id`, `height` high.
void drawMinAnglePlot(const char* id, const WorkerStatus& status, std::span<const HistoryRow> history,
                      bool fractionBelow10, const char* yLabel, const char* seriesLabel, PlotMarker marker,
                      float height, const BesideRun* beside = nullptr);

// The "iteration 0" checkbox of a histogram: its outline, the run's
// distribution at iteration 0, shown or not.
void drawInitialToggle(bool& showInitial);

// Bins summed `factor` at a time (the last bin takes what is left).
std::vector<std::size_t> mergeBins(std::span<const std::size_t> bins, int factor);

} // namespace vdt::ui
