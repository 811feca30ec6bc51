#pragma once
// The 3D plot columns: the energy, the minimum dihedral angle (or the share
// of slivers) against iteration, and the dihedral angles of the current
// snapshot with iteration 0 as an outline.
#include "optim/worker/optimization_worker.h"
#include "optim/worker/snapshot3.h"
#include "ui/panels/panel_plots.h"

#include <span>

namespace vdt::ui {

struct PlotsState3 {
  bool logDeficit = false;
  bool sliverFraction = false; // plot the share of tets with min dihedral < 10° instead of the minimum
  int binDeg = 1;              // dihedral histogram bin width: 1, 2, 3, 5 or 10 degrees
  bool showInitial = true;
};

// The split view's second run for the 3D plots (run null: no split view).
struct Beside3 {
  const BesideRun* run = nullptr;
  const Snapshot3* snapshot = nullptr; // its newest, may be null
  explicit operator bool() const { return run != nullptr; }
};

// The dihedral histogram as drawn: the snapshot's 1° bins merged to the
// bin width, with iteration 0 as the outline, or, with `beside`, the
// second run's dihedral angles as the outline (each named by its energy).
Histogram dihedralHistogram3(const Snapshot3* current, const PlotsState3& state, Beside3 beside = {});

// Each draws into the current cell, filling its remaining height; `current`
// (the snapshot shown) may be null.
void drawEnergyPanel3(const WorkerStatus& status, std::span<const HistoryRow> history,
                      const Snapshot3* current, PlotsState3& state, Beside3 beside = {});
void drawMinDihedralPanel3(const WorkerStatus& status, std::span<const HistoryRow> history,
                           const Snapshot3* current, PlotsState3& state, Beside3 beside = {});
void drawDihedralHistogram3(const Snapshot3* current, PlotsState3& state, Beside3 beside = {});

} // namespace vdt::ui
