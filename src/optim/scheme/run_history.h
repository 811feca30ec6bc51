#pragma once
// The history of a run, one row per iteration (row 0: the starting mesh),
// and its CSV form: history.csv of `vdt optimize` and the window's export
// have the same columns, those of SPEC §3.
#include "optim/scheme/iteration_record.h"

#include <cstddef>
#include <span>
#include <string>

namespace vdt {

struct HistoryRow {
  int iteration = 0;
  double energy = 0.0;
  double maxDisplacement = 0.0;
  std::size_t flips = 0;
  std::size_t rebuilds = 0; // repairs that fell back to a rebuild (3D; 0 in 2D)
  double seconds = 0.0;
  // The state after the iteration, measured by the visualiser's worker for
  // its plots (0 in `vdt optimize`, which does not measure every iteration):
  // the smallest angle (a triangle's angle in 2D, a tet's dihedral angle in
  // 3D) and the share of elements whose smallest angle is below 10°.
  double minAngleDeg = 0.0;
  double fracMinAngleLt10 = 0.0;
};

// The row of an iteration's record (its quality fields left at 0).
HistoryRow historyRow(const IterationRecord& record, std::size_t rebuilds = 0);

// "iteration,energy,max_displacement,flips,seconds" and one line a row.
std::string historyCsvHeader();
std::string historyCsvLine(const HistoryRow& row);
// The header, then `initial` (iteration 0), then each row.
std::string historyCsv(const HistoryRow& initial, std::span<const HistoryRow> rows);

} // namespace vdt
