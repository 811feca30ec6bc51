#pragma once
// The 2D plot columns: the energy with the minimum angle below it (the
// worker's history plus iteration 0), and the distributions of the current
// snapshot with iteration 0 as an outline: the interior angles and the cross
// ratio ρ of the interior edges (SPEC §1.2).
#include "optim/worker/optimization_worker.h"
#include "optim/worker/snapshot2.h"
#include "ui/panels/panel_plots.h"
#include "ui/panels/run_history_view2.h"

#include <cstdint>
#include <span>
#include <vector>

namespace vdt::ui {

struct EnergyPanelState2 {
  bool logDeficit = false; // plot E_best − E_k on a log axis
  bool showMinAngle = true;
};

struct HistogramPanelState2 {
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
  Cache angleBeside, rhoBeside; // the split view's second run
};

struct PlotsState2 {
  EnergyPanelState2 energy;
  HistogramPanelState2 histograms;
  // The snapshots these panels saw: the histograms' counts and outline, the
  // minimum angle's marker (and the statistics' figures).
  RunHistoryView2 run;
  // The same of the split view's second run (cleared without one).
  RunHistoryView2 besideRun;
};

// The split view's second run for the 2D plots: its curves' source and its
// snapshots' measures (both null: no split view).
struct Beside2 {
  const BesideRun* run = nullptr;
  const RunHistoryView2* view = nullptr;
  explicit operator bool() const { return run && view; }
};

// The angle histogram as drawn: the run's interior angles over [0°, 180°]
// with iteration 0 as the outline, or, with `beside`, the second run's
// angles as the outline (each named by its energy).
Histogram angleHistogram2(const RunHistoryView2& run, HistogramPanelState2& state, Beside2 beside = {});

// Each draws into the current cell, filling its remaining height.
void drawEnergyPanel2(const WorkerStatus& status, std::span<const HistoryRow> history,
                      const RunHistoryView2& run, const Snapshot2* current, EnergyPanelState2& state,
                      Beside2 beside = {});
void drawAngleHistogram2(const RunHistoryView2& run, HistogramPanelState2& state, Beside2 beside = {});
void drawCrossRatioHistogram2(const RunHistoryView2& run, HistogramPanelState2& state, Beside2 beside = {});

} // namespace vdt::ui
