#include "ui/panels/panel_plots2.h"

#include "ui/panels/panel_plots.h"
#include "ui/widgets/panel_common.h"

#include <algorithm>

namespace vdt::ui {

namespace {

void refresh(HistogramPanelState2::Cache& cache, const RunHistoryView2& run, float lo, float hi, float bin,
             const std::vector<double>& (*values)(const SnapshotMetrics2&)) {
  if (cache.version == run.version() && cache.bin == bin && cache.lo == lo && cache.hi == hi)
    return;
  cache.version = run.version();
  cache.bin = bin;
  cache.lo = lo;
  cache.hi = hi;
  const auto& now = values(run.current());
  cache.counts = binCounts(now, lo, hi, bin);
  cache.initial =
      run.hasInitial() ? binCounts(values(run.initial()), lo, hi, bin) : std::vector<std::size_t>{};
  cache.outside = std::size_t(
      std::count_if(now.begin(), now.end(), [&](double v) { return !(v >= double(lo) && v <= double(hi)); }));
}

const std::vector<double>& angles(const SnapshotMetrics2& m) {
  return m.anglesDeg;
}
const std::vector<double>& rhos(const SnapshotMetrics2& m) {
  return m.crossRatios;
}

// A cache's counts over [lo, hi], with iteration 0's as the outline when shown.
Histogram cachedHistogram(const HistogramPanelState2::Cache& cache, bool showInitial, const char* xLabel) {
  return {.lo = double(cache.lo),
          .hi = double(cache.hi),
          .binWidth = double(cache.bin),
          .counts = cache.counts,
          .overlay = showInitial ? cache.initial : std::vector<std::size_t>{},
          .xLabel = xLabel};
}

// The run's histogram (refreshed into `cache`) and, with `beside`, the
// second run's counts (into `besideCache`) as its outline in place of
// iteration 0.
Histogram histogramOf(const RunHistoryView2& run, HistogramPanelState2::Cache& cache,
                      HistogramPanelState2::Cache& besideCache, float lo, float hi, float bin,
                      bool showInitial, const char* xLabel, Beside2 beside,
                      const std::vector<double>& (*values)(const SnapshotMetrics2&)) {
  refresh(cache, run, lo, hi, bin, values);
  if (!beside)
    return cachedHistogram(cache, showInitial, xLabel);
  refresh(besideCache, *beside.view, lo, hi, bin, values);
  return besideHistogram(cachedHistogram(cache, false, xLabel), besideCache.counts, beside.run->firstName,
                         beside.run->name);
}

} // namespace

void drawEnergyPanel2(const WorkerStatus& status, std::span<const HistoryRow> history,
                      const RunHistoryView2& run, const Snapshot2* current, EnergyPanelState2& state,
                      Beside2 beside) {
  ImGui::Checkbox("log deficit", &state.logDeficit);
  itemTooltip("Plot E_best - E_k on a log scale (E_best: the largest energy so far), "
              "which shows the convergence rate.");
  ImGui::SameLine();
  ImGui::Checkbox("min angle", &state.showMinAngle);

  const float h = plotHeight(state.showMinAngle ? 2 : 1);
  drawEnergyPlot(status, history, state.logDeficit, current, h, beside.run);
  if (state.showMinAngle) {
    // The marker at the snapshot shown, measured as the panels measure it.
    PlotMarker marker;
    if (current && !run.iterations().empty())
      marker = {true, run.iterations().back(), run.minAngleDeg().back()};
    drawMinAnglePlot("##minangle", status, history, false, "min angle (deg)", "min angle", marker, h,
                     beside.run);
  }
}

Histogram angleHistogram2(const RunHistoryView2& run, HistogramPanelState2& state, Beside2 beside) {
  return histogramOf(run, state.angleCache, state.angleBeside, 0.0f, 180.0f, state.angleBinDeg,
                     state.showInitial, "interior angle (deg)", beside, angles);
}

void drawAngleHistogram2(const RunHistoryView2& run, HistogramPanelState2& state, Beside2 beside) {
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.45f);
  ImGui::SliderFloat("bin (deg)", &state.angleBinDeg, 0.5f, 10.0f, "%.1f");
  state.angleBinDeg = std::clamp(state.angleBinDeg, 0.1f, 90.0f);
  if (!beside) { // in the split view the outline is the second run's (the legend says so)
    ImGui::SameLine();
    drawInitialToggle(state.showInitial);
  }

  const Histogram h = angleHistogram2(run, state, beside);
  const auto& m = run.current();
  ImGui::Text("[50, 70] deg: %.1f%%   min %.2f  max %.2f", 100.0 * m.fracAngles50to70, m.angleMinDeg,
              m.angleMaxDeg);
  if (beside) {
    const auto& b = beside.view->current();
    ImGui::Text("%s: %.1f%%   min %.2f  max %.2f", beside.run->name, 100.0 * b.fracAngles50to70,
                b.angleMinDeg, b.angleMaxDeg);
  }
  drawHistogram("##angles", h, ImVec2(-1.0f, plotHeight(1)));
}

void drawCrossRatioHistogram2(const RunHistoryView2& run, HistogramPanelState2& state, Beside2 beside) {
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.45f);
  ImGui::SliderFloat("bin", &state.rhoBin, 0.005f, 0.2f, "%.3f", ImGuiSliderFlags_Logarithmic);
  state.rhoBin = std::clamp(state.rhoBin, 0.001f, 1.0f);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);
  ImGui::SliderFloat("max rho", &state.rhoHi, 1.2f, 5.0f, "%.1f");
  state.rhoHi = std::max(state.rhoHi, state.rhoLo + 0.1f);

  const Histogram h =
      histogramOf(run, state.rhoCache, state.rhoBeside, state.rhoLo, state.rhoHi, state.rhoBin,
                  state.showInitial, "cross ratio rho of interior edges", beside, rhos);
  const auto& m = run.current();
  ImGui::Text("rho in [0.9, 1.1]: %.1f%% of %zu", 100.0 * m.fracCrossRatio09to11, m.crossRatios.size());
  if (beside) {
    ImGui::SameLine();
    ImGui::Text("  %s: %.1f%%", beside.run->name, 100.0 * beside.view->current().fracCrossRatio09to11);
  } else if (state.rhoCache.outside > 0) {
    ImGui::SameLine();
    ImGui::TextDisabled("(%zu above %.1f)", state.rhoCache.outside, double(state.rhoHi));
  }
  drawHistogram("##rho", h, ImVec2(-1.0f, plotHeight(1)));
}

} // namespace vdt::ui
