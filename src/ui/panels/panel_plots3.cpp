#include "ui/panels/panel_plots3.h"

#include "ui/panels/panel_plots.h"
#include "ui/widgets/panel_common.h"

namespace vdt::ui {

void drawEnergyPanel3(const WorkerStatus& status, std::span<const HistoryRow> history,
                      const Snapshot3* current, PlotsState3& state, Beside3 beside) {
  ImGui::Checkbox("log deficit", &state.logDeficit);
  itemTooltip("Plot E_best - E_k on a log scale (E_best: the largest energy so far).");
  drawEnergyPlot(status, history, state.logDeficit, current, plotHeight(1), beside.run);
}

void drawMinDihedralPanel3(const WorkerStatus& status, std::span<const HistoryRow> history,
                           const Snapshot3* current, PlotsState3& state, Beside3 beside) {
  ImGui::Checkbox("% of tets < 10 deg", &state.sliverFraction);
  itemTooltip("Plot the share of tets whose smallest dihedral angle is below 10 deg\n"
              "instead of the smallest angle of all (which a single hull sliver decides).");
  const bool fraction = state.sliverFraction;
  PlotMarker marker;
  if (current) {
    const Quality3& q = current->quality;
    marker = {true, double(current->iteration), fraction ? 100.0 * q.fracMinDihedralLt10 : q.dihedralMinDeg};
    ImGui::SameLine();
    ImGui::TextDisabled(fraction ? "now %.2f%%" : "now %.3g deg", marker.y);
  }
  drawMinAnglePlot("##mindihedral", status, history, fraction,
                   fraction ? "tets with min dihedral < 10 deg (%)" : "min dihedral (deg)",
                   fraction ? "< 10 deg" : "min dihedral", marker, plotHeight(1), beside.run);
}

Histogram dihedralHistogram3(const Snapshot3* current, const PlotsState3& state, Beside3 beside) {
  Histogram h;
  h.lo = 0.0;
  h.hi = 180.0;
  h.binWidth = double(state.binDeg);
  h.xLabel = "dihedral angle (deg)";
  if (!current)
    return h;
  h.counts = mergeBins(current->quality.dihedralHistogram, state.binDeg);
  if (beside)
    return besideHistogram(h,
                           beside.snapshot
                               ? mergeBins(beside.snapshot->quality.dihedralHistogram, state.binDeg)
                               : std::vector<std::size_t>{},
                           beside.run->firstName, beside.run->name);
  // Iteration 0 is its own overlay.
  const Snapshot3* zero = current->initial          ? current->initial.get()
                          : current->iteration == 0 ? current
                                                    : nullptr;
  if (state.showInitial && zero)
    h.overlay = mergeBins(zero->quality.dihedralHistogram, state.binDeg);
  return h;
}

void drawDihedralHistogram3(const Snapshot3* current, PlotsState3& state, Beside3 beside) {
  static constexpr int kBins[] = {1, 2, 3, 5, 10};
  static constexpr const char* kBinNames[] = {"1 deg", "2 deg", "3 deg", "5 deg", "10 deg"};
  int index = 0;
  for (int i = 0; i < 5; ++i)
    if (kBins[i] == state.binDeg)
      index = i;
  ImGui::SetNextItemWidth(ImGui::CalcTextSize("10 deg").x + ImGui::GetFrameHeight() +
                          2.0f * ImGui::GetStyle().FramePadding.x);
  if (ImGui::Combo("bin", &index, kBinNames, 5))
    state.binDeg = kBins[index];
  if (!beside) { // in the split view the outline is the second run's (the legend says so)
    ImGui::SameLine();
    drawInitialToggle(state.showInitial);
  }
  drawHistogram("##dihedral", dihedralHistogram3(current, state, beside), ImVec2(-1.0f, plotHeight(1)));
}

} // namespace vdt::ui
