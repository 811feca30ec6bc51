#include "ui/panels/panel_energy.h"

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

void energySeries2(const WorkerStatus& status, std::span<const HistoryRow> history, bool deficit,
                   std::vector<double>& x, std::vector<double>& y) {
  iterationSeries(
      status.hasScene, status.initial.energy, history, [](const HistoryRow& row) { return row.energy; }, x,
      y);
  if (deficit)
    toDeficit(y);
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

void drawEnergyPanel2(const WorkerStatus& status, std::span<const HistoryRow> history,
                      const RunHistoryView& run, const Snapshot2* current, EnergyPanelState2& state) {
  ImGui::Checkbox("log deficit", &state.logDeficit);
  itemTooltip("Plot E_best - E_k on a log scale (E_best: the largest energy so far), "
              "which shows the convergence rate.");
  ImGui::SameLine();
  ImGui::Checkbox("min angle", &state.showMinAngle);

  std::vector<double> x, y;
  energySeries2(status, history, state.logDeficit, x, y);
  const LinePlot plot = energyPlot(x, y, state.logDeficit, status.initial.energy, current != nullptr,
                                   current ? current->iteration : 0, current ? current->energy : 0.0);
  const float avail = ImGui::GetContentRegionAvail().y;
  const float spacing = ImGui::GetStyle().ItemSpacing.y;
  const float h = state.showMinAngle ? 0.5f * (avail - spacing) : avail;
  drawLinePlot("##energy", plot, ImVec2(-1.0f, std::max(h, 80.0f)));

  if (state.showMinAngle) {
    LinePlot angle;
    angle.xLabel = "iteration";
    angle.wholeX = true;
    angle.yLabel = "min angle (deg)";
    // From the worker's history: every iteration, also those no frame showed.
    std::vector<double> ax, ay;
    iterationSeries(
        status.hasScene, status.initial.minAngleDeg, history,
        [](const HistoryRow& row) { return row.minAngleDeg; }, ax, ay);
    angle.series.push_back({"min angle", ax, ay, 0});
    if (current && !run.iterations().empty()) {
      angle.hasMarker = true;
      angle.markerX = run.iterations().back();
      angle.markerY = run.minAngleDeg().back();
    }
    drawLinePlot("##minangle", angle, ImVec2(-1.0f, std::max(h, 80.0f)));
  }
}

} // namespace vdt::ui
