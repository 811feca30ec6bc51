#include "ui/panels/panel_plots.h"

#include "ui/widgets/panel_common.h"

#include <algorithm>

namespace vdt::ui {

void toDeficit(std::vector<double>& y) {
  if (y.empty())
    return;
  const double best = *std::max_element(y.begin(), y.end());
  for (double& e : y)
    e = best - e;
}

void energySeries(const WorkerStatus& status, std::span<const HistoryRow> history, bool deficit,
                  std::vector<double>& x, std::vector<double>& y) {
  iterationSeries(
      status.hasScene, status.initial.energy, history, [](const HistoryRow& row) { return row.energy; }, x,
      y);
  if (deficit)
    toDeficit(y);
}

void minAngleSeries(const WorkerStatus& status, std::span<const HistoryRow> history, bool fractionBelow10,
                    std::vector<double>& x, std::vector<double>& y) {
  iterationSeries(
      status.hasScene, fractionBelow10 ? 100.0 * status.initial.fracMinAngleLt10 : status.initial.minAngleDeg,
      history,
      [&](const HistoryRow& row) { return fractionBelow10 ? 100.0 * row.fracMinAngleLt10 : row.minAngleDeg; },
      x, y);
}

LinePlot energyPlot(const std::vector<double>& x, const std::vector<double>& y, bool deficit,
                    double initialEnergy, bool hasCurrent, int currentIteration, double currentEnergy) {
  LinePlot plot;
  plot.xLabel = "iteration";
  plot.wholeX = true;
  plot.yLabel = deficit ? "E_best - E (log)" : "energy";
  plot.logY = deficit;
  plot.series.push_back({deficit ? "deficit" : "energy", x, y, 0});
  if (hasCurrent && !y.empty()) {
    plot.hasMarker = true;
    plot.markerX = double(currentIteration);
    // In the deficit view y[0] = E_best − E_0, which gives E_best back.
    const double best = y.front() + initialEnergy;
    plot.markerY = deficit ? best - currentEnergy : currentEnergy;
  }
  return plot;
}

float plotHeight(int parts) {
  const float avail = ImGui::GetContentRegionAvail().y;
  const float spacing = ImGui::GetStyle().ItemSpacing.y;
  return std::max((avail - float(parts - 1) * spacing) / float(parts), 80.0f);
}

namespace {

// The second run's series beside the first's, both named by their energies.
void addBeside(LinePlot& plot, const BesideRun& beside, const std::vector<double>& x,
               const std::vector<double>& y) {
  plot.series.front().label = beside.firstName;
  plot.series.push_back({beside.name, x, y, 0});
}

} // namespace

LinePlot energyCurves(const WorkerStatus& status, std::span<const HistoryRow> history, bool deficit,
                      const StateStamp* current, const BesideRun* beside, CurveData& data) {
  energySeries(status, history, deficit, data.x[0], data.y[0]);
  LinePlot plot = energyPlot(data.x[0], data.y[0], deficit, status.initial.energy, current != nullptr,
                             current ? current->iteration : 0, current ? current->energy : 0.0);
  if (beside && beside->status) {
    energySeries(*beside->status, beside->history, deficit, data.x[1], data.y[1]);
    addBeside(plot, *beside, data.x[1], data.y[1]);
  }
  return plot;
}

LinePlot minAngleCurves(const WorkerStatus& status, std::span<const HistoryRow> history, bool fractionBelow10,
                        const char* yLabel, const char* seriesLabel, PlotMarker marker,
                        const BesideRun* beside, CurveData& data) {
  // From the worker's history: every iteration, also those no frame showed.
  minAngleSeries(status, history, fractionBelow10, data.x[0], data.y[0]);
  LinePlot plot;
  plot.xLabel = "iteration";
  plot.wholeX = true;
  plot.yLabel = yLabel;
  plot.series.push_back({seriesLabel, data.x[0], data.y[0], 0});
  plot.hasMarker = marker.shown;
  plot.markerX = marker.x;
  plot.markerY = marker.y;
  if (beside && beside->status) {
    minAngleSeries(*beside->status, beside->history, fractionBelow10, data.x[1], data.y[1]);
    addBeside(plot, *beside, data.x[1], data.y[1]);
  }
  return plot;
}

Histogram besideHistogram(Histogram first, std::vector<std::size_t> secondCounts, const char* firstName,
                          const char* secondName) {
  first.overlay = std::move(secondCounts);
  first.label = firstName;
  first.overlayLabel = secondName;
  return first;
}

void drawEnergyPlot(const WorkerStatus& status, std::span<const HistoryRow> history, bool deficit,
                    const StateStamp* current, float height, const BesideRun* beside) {
  CurveData data;
  drawLinePlot("##energy", energyCurves(status, history, deficit, current, beside, data),
               ImVec2(-1.0f, height));
}

void drawMinAnglePlot(const char* id, const WorkerStatus& status, std::span<const HistoryRow> history,
                      bool fractionBelow10, const char* yLabel, const char* seriesLabel, PlotMarker marker,
                      float height, const BesideRun* beside) {
  CurveData data;
  drawLinePlot(id,
               minAngleCurves(status, history, fractionBelow10, yLabel, seriesLabel, marker, beside, data),
               ImVec2(-1.0f, height));
}

void drawInitialToggle(bool& showInitial) {
  ImGui::Checkbox("iteration 0", &showInitial);
  itemTooltip("Outline: the distribution at iteration 0 of this run.");
}

std::vector<std::size_t> mergeBins(std::span<const std::size_t> bins, int factor) {
  const std::size_t f = std::size_t(std::max(factor, 1));
  std::vector<std::size_t> out((bins.size() + f - 1) / f, 0);
  for (std::size_t i = 0; i < bins.size(); ++i)
    out[i / f] += bins[i];
  return out;
}

} // namespace vdt::ui
