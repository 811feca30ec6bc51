#pragma once
// Distributions of the current snapshot with iteration 0 as an outline: the
// interior angles and the cross ratio ρ of the interior edges (SPEC §1.2).
#include "ui/panels/run_history_view.h"
#include "ui/widgets/plot_widget.h"

#include <cstdint>

namespace vdt::ui {

struct HistogramPanelState {
  float angleBinDeg = 2.0f;
  float rhoBin = 0.02f;
  float rhoLo = 0.0f, rhoHi = 2.0f; // ρ has no upper bound; the rest is counted as "outside"
  bool showInitial = true;

  // Binning 3 angles per triangle every frame would cost more than drawing;
  // counts are kept until the snapshot or the bins change.
  struct Cache {
    std::uint64_t version = ~std::uint64_t(0);
    float bin = 0.0f, lo = 0.0f, hi = 0.0f;
    std::vector<std::size_t> counts, initial;
    std::size_t outside = 0;
  };
  Cache angleCache, rhoCache;
};

// Draws into the current window, filling its remaining height.
void drawAngleHistogram(const RunHistoryView& run, HistogramPanelState& state);
void drawCrossRatioHistogram(const RunHistoryView& run, HistogramPanelState& state);

} // namespace vdt::ui
