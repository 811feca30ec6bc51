#include "ui/panels/panel_histograms2.h"

#include "ui/widgets/panel_common.h"

#include <algorithm>

namespace vdt::ui {

namespace {

void refresh(HistogramPanelState::Cache& cache, const RunHistoryView& run, float lo, float hi, float bin,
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

} // namespace

void drawAngleHistogram(const RunHistoryView& run, HistogramPanelState& state) {
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.45f);
  ImGui::SliderFloat("bin (deg)", &state.angleBinDeg, 0.5f, 10.0f, "%.1f");
  state.angleBinDeg = std::clamp(state.angleBinDeg, 0.1f, 90.0f);
  ImGui::SameLine();
  ImGui::Checkbox("iteration 0", &state.showInitial);
  itemTooltip("Outline: the distribution at iteration 0 of this run.");

  refresh(state.angleCache, run, 0.0f, 180.0f, state.angleBinDeg, angles);
  Histogram h;
  h.lo = 0.0;
  h.hi = 180.0;
  h.binWidth = state.angleBinDeg;
  h.counts = state.angleCache.counts;
  if (state.showInitial)
    h.overlay = state.angleCache.initial;
  h.xLabel = "interior angle (deg)";
  const auto& m = run.current();
  ImGui::Text("[50, 70] deg: %.1f%%   min %.2f  max %.2f", 100.0 * m.fracAngles50to70, m.angleMinDeg,
              m.angleMaxDeg);
  drawHistogram("##angles", h, ImVec2(-1.0f, std::max(ImGui::GetContentRegionAvail().y, 80.0f)));
}

void drawCrossRatioHistogram(const RunHistoryView& run, HistogramPanelState& state) {
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.45f);
  ImGui::SliderFloat("bin", &state.rhoBin, 0.005f, 0.2f, "%.3f", ImGuiSliderFlags_Logarithmic);
  state.rhoBin = std::clamp(state.rhoBin, 0.001f, 1.0f);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);
  ImGui::SliderFloat("max rho", &state.rhoHi, 1.2f, 5.0f, "%.1f");
  state.rhoHi = std::max(state.rhoHi, state.rhoLo + 0.1f);

  refresh(state.rhoCache, run, state.rhoLo, state.rhoHi, state.rhoBin, rhos);
  Histogram h;
  h.lo = state.rhoLo;
  h.hi = state.rhoHi;
  h.binWidth = state.rhoBin;
  h.counts = state.rhoCache.counts;
  if (state.showInitial)
    h.overlay = state.rhoCache.initial;
  h.xLabel = "cross ratio rho of interior edges";
  const auto& m = run.current();
  ImGui::Text("rho in [0.9, 1.1]: %.1f%% of %zu", 100.0 * m.fracCrossRatio09to11, m.crossRatios.size());
  if (state.rhoCache.outside > 0) {
    ImGui::SameLine();
    ImGui::TextDisabled("(%zu above %.1f)", state.rhoCache.outside, double(state.rhoHi));
  }
  drawHistogram("##rho", h, ImVec2(-1.0f, std::max(ImGui::GetContentRegionAvail().y, 80.0f)));
}

} // namespace vdt::ui
