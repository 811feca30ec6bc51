#pragma once
// The statistics table of both dimensions: size and quality of the snapshot
// shown and the cost of its iteration, one "label | value" row each, and in
// the split view one value column per run, so the two read across. The
// rows common to both dimensions and the table are here; each dimension's
// rows are in panel_statistics2.h and panel_statistics3.h.
#include "optim/scheme/run_history.h"
#include "ui/widgets/panel_common.h"

#include <cstdio>
#include <span>
#include <string>
#include <vector>

namespace vdt::ui {

// A value in `unit` (empty: none) is shown as "12.5 deg" alone; in the split
// view's narrow columns the unit goes to the label, "min angle (deg)".
struct StatisticsRow {
  std::string label, value, unit;
};
using StatisticsRows = std::vector<StatisticsRow>;

// A row whose value is formatted as printf formats `fmt`.
template <class... Args> void addRow(StatisticsRows& rows, const char* label, const char* fmt, Args... args) {
  char value[96];
  std::snprintf(value, sizeof value, fmt, args...);
  rows.push_back({label, value, {}});
}
// The same, with the value's unit.
template <class... Args>
void addMeasure(StatisticsRows& rows, const char* label, const char* unit, const char* fmt, Args... args) {
  addRow(rows, label, fmt, args...);
  rows.back().unit = unit;
}

// The history row of `iteration` (history rows are 1-based and in order),
// or null for iteration 0 or one the history does not hold.
const HistoryRow* historyRow(std::span<const HistoryRow> history, int iteration);

// The energy, its ratio to that of as many regular elements, and the
// smallest and largest angle (`angle` names which: "angle", "dihedral").
void addEnergyRows(StatisticsRows& rows, double energy, double energyRatio, const char* angle,
                   double minAngleDeg, double maxAngleDeg);

// The vertex step shown (thesis scheme, V), when there is one: the vertex,
// what became of its move (`moved`: the text for a move made; `element`
// names what a skipped move would have inverted), its flips and the energy
// after it with the change it made.
template <class Step>
void addVertexStepRows(StatisticsRows& rows, const Step& v, std::size_t done, const char* moved,
                       const char* element) {
  if (v.vertex == Step::kNone)
    return;
  if (v.dragged)
    addRow(rows, "vertex step", "vertex %u, dragged", v.vertex);
  else
    addRow(rows, "vertex step", "vertex %u (%zu done)", v.vertex, done);
  if (v.moved)
    addRow(rows, "  move", "%s", moved);
  else
    addRow(rows, "  move", "skipped (zero gradient, or it would invert a %s)", element);
  addRow(rows, "  flips", "%zu", v.repair.flips);
  addRow(rows, "  energy change", "%+.6g (now %.9g)", v.energyChange, v.energy);
}

// One run's column: its rows (none: `absent` is said, greyed) under
// `heading` (null: no header row; the split view names each run).
struct StatisticsColumn {
  const char* heading = nullptr;
  const StatisticsRows* rows = nullptr;
  const char* absent = "no scene loaded";
};

// The table as drawn: a label and one cell per column for every label of
// any column (the first's in its order, then those only a later one has: a
// vertex step the other run did not take), "-" where a column lacks it and
// the column's `absent` in the iteration row of one with no rows. `key` is
// the label without its unit (the measure glossary's).
struct StatisticsTableRow {
  std::string key, label;
  std::vector<std::string> cells;
};
std::vector<StatisticsTableRow> statisticsTable(std::span<const StatisticsColumn> columns);

// Draws statisticsTable(columns) into the current window as table `id`,
// with the columns' headings when any has one.
void drawStatisticsTable(const char* id, std::span<const StatisticsColumn> columns);

} // namespace vdt::ui
