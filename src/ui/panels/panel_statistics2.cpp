#include "ui/panels/panel_statistics2.h"

#include "ui/panels/panel_statistics.h"

namespace vdt::ui {

void drawStatisticsPanel2(const Snapshot2* s, const SnapshotMetrics2& m,
                          std::span<const HistoryRow> history) {
  drawStatisticsTable("##stats", s, "no scene loaded", [&](const Snapshot2& snap) {
    tableRowf("vertices", "%zu", snap.positions.size());
    tableRowf("triangles", "%zu", snap.triangles.size());
    // The snapshot's own flips; with a publish interval the history row also
    // counts those of iterations the UI was not shown.
    if (const HistoryRow* r = historyRow(history, snap.iteration)) {
      tableRowf("flips last iteration", "%zu", r->flips);
      tableRowf("iteration time", "%.2f ms", 1e3 * r->seconds);
    } else {
      tableRowf("flips last iteration", "%zu", snap.flippedEdges.size());
      tableRowf("iteration time", "%s", "-");
    }
    drawEnergyRows(snap.energy, m.energyRatio, "angle", m.angleMinDeg, m.angleMaxDeg);
    tableRowf("angles in [50, 70] deg", "%.2f%%", 100.0 * m.fracAngles50to70);
    tableRowf("min angle < 30 deg", "%.2f%% of triangles", 100.0 * m.fracMinAngleLt30);
    tableRowf("rho in [0.9, 1.1]", "%.2f%% of edges", 100.0 * m.fracCrossRatio09to11);
    drawVertexStepRows(snap.vertexStep, snap.verticesDone, "moved", "triangle");
  });
}

} // namespace vdt::ui
