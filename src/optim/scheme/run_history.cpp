#include "optim/scheme/run_history.h"

#include <cstdio>

namespace vdt {

HistoryRow historyRow(const IterationRecord& r, std::size_t rebuilds) {
  HistoryRow row;
  row.iteration = r.iteration;
  row.energy = r.energy;
  row.maxDisplacement = r.maxDisplacement;
  row.flips = r.flips;
  row.rebuilds = rebuilds;
  row.seconds = r.seconds;
  return row;
}

std::string historyCsvHeader() {
  return "iteration,energy,max_displacement,flips,seconds\n";
}

std::string historyCsvLine(const HistoryRow& r) {
  char line[160];
  std::snprintf(line, sizeof line, "%d,%.17g,%.17g,%zu,%.6f\n", r.iteration, r.energy, r.maxDisplacement,
                r.flips, r.seconds);
  return line;
}

std::string historyCsv(const HistoryRow& initial, std::span<const HistoryRow> rows) {
  std::string csv = historyCsvHeader() + historyCsvLine(initial);
  for (const HistoryRow& r : rows)
    csv += historyCsvLine(r);
  return csv;
}

} // namespace vdt
