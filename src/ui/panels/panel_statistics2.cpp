#include "ui/panels/panel_statistics2.h"

namespace vdt::ui {

StatisticsRows statisticsRows2(const Snapshot2& s, const SnapshotMetrics2& m,
                               std::span<const HistoryRow> history) {
  StatisticsRows rows;
  addRow(rows, "iteration", "%d", s.iteration);
  addRow(rows, "vertices", "%zu", s.positions.size());
  addRow(rows, "triangles", "%zu", s.triangles.size());
  // The snapshot's own flips; with a publish interval the history row also
  // counts those of iterations the UI was not shown.
  if (const HistoryRow* r = historyRow(history, s.iteration)) {
    addRow(rows, "flips last iteration", "%zu", r->flips);
    addMeasure(rows, "iteration time", "ms", "%.2f", 1e3 * r->seconds);
  } else {
    addRow(rows, "flips last iteration", "%zu", s.flippedEdges.size());
    addRow(rows, "iteration time", "%s", "-");
  }
  addEnergyRows(rows, s.energy, m.energyRatio, "angle", m.angleMinDeg, m.angleMaxDeg);
  // Shares (the labels' tooltips say of what): a value fits a split view's column.
  addRow(rows, "angles 50-70 deg", "%.2f%%", 100.0 * m.fracAngles50to70);
  addRow(rows, "min angle < 30 deg", "%.2f%%", 100.0 * m.fracMinAngleLt30);
  addRow(rows, "rho in [0.9, 1.1]", "%.2f%%", 100.0 * m.fracCrossRatio09to11);
  addVertexStepRows(rows, s.vertexStep, s.verticesDone, "moved", "triangle");
  return rows;
}

} // namespace vdt::ui
