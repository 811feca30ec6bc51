#include "ui/panels/panel_statistics.h"

#include <string>

namespace vdt::ui {

const HistoryRow* historyRow(std::span<const HistoryRow> history, int iteration) {
  if (iteration < 1 || std::size_t(iteration) > history.size())
    return nullptr;
  const HistoryRow& row = history[std::size_t(iteration) - 1];
  return row.iteration == iteration ? &row : nullptr;
}

void drawEnergyRows(double energy, double energyRatio, const char* angle, double minAngleDeg,
                    double maxAngleDeg) {
  tableRowf("energy", "%.10g", energy);
  tableRowf("energy ratio", "%.6f", energyRatio);
  tableRowf((std::string("min ") + angle).c_str(), "%.3f deg", minAngleDeg);
  tableRowf((std::string("max ") + angle).c_str(), "%.3f deg", maxAngleDeg);
}

} // namespace vdt::ui
