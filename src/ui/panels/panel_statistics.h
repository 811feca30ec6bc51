#pragma once
// The statistics table of both dimensions: size and quality of the snapshot
// shown and the cost of its iteration, one "label | value" row each. The
// frame and the iteration row are here; each dimension's rows are in
// panel_statistics2.h and panel_statistics3.h.
#include "optim/scheme/run_history.h"
#include "ui/widgets/panel_common.h"

#include <span>

namespace vdt::ui {

// The history row of `iteration` (history rows are 1-based and in order),
// or null for iteration 0 or one the history does not hold.
const HistoryRow* historyRow(std::span<const HistoryRow> history, int iteration);

// The energy, its ratio to that of as many regular elements, and the
// smallest and largest angle (`angle` names which: "angle", "dihedral").
void drawEnergyRows(double energy, double energyRatio, const char* angle, double minAngleDeg,
                    double maxAngleDeg);

// The vertex step shown (thesis scheme, V), when there is one: the vertex,
// what became of its move (`moved`: the text for a move made; `element`
// names what a skipped move would have inverted), its flips and the energy
// after it with the change it made.
template <class Step>
void drawVertexStepRows(const Step& v, std::size_t done, const char* moved, const char* element) {
  if (v.vertex == Step::kNone)
    return;
  tableRowf("vertex step", "vertex %u (%zu done)", v.vertex, done);
  if (v.moved)
    tableRowf("  move", "%s", moved);
  else
    tableRowf("  move", "skipped (zero gradient, or it would invert a %s)", element);
  tableRowf("  flips", "%zu", v.repair.flips);
  tableRowf("  energy change", "%+.6g (now %.9g)", v.energyChange, v.energy);
}

// Draws into the current window: `absent`, greyed, while there is no
// snapshot; else table `id` with the iteration, then rows(*s), which adds
// its rows with tableRowf.
template <class Snapshot, class Rows>
void drawStatisticsTable(const char* id, const Snapshot* s, const char* absent, Rows rows) {
  if (!s) {
    ImGui::TextDisabled("%s", absent);
    return;
  }
  if (!ImGui::BeginTable(id, 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit))
    return;
  tableRowf("iteration", "%d", s->iteration);
  rows(*s);
  ImGui::EndTable();
}

} // namespace vdt::ui
