#include "ui/panels/panel_statistics2.h"

#include "ui/widgets/panel_common.h"

#include <cstdio>

namespace vdt::ui {

const HistoryRow* historyRow(std::span<const HistoryRow> history, int iteration) {
  if (iteration < 1 || std::size_t(iteration) > history.size())
    return nullptr;
  const HistoryRow& row = history[std::size_t(iteration) - 1];
  return row.iteration == iteration ? &row : nullptr;
}

void drawStatisticsPanel2(const Snapshot2* s, const SnapshotMetrics2& m,
                          std::span<const HistoryRow> history) {
  if (!s) {
    ImGui::TextDisabled("no scene loaded");
    return;
  }
  if (!ImGui::BeginTable("##stats", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit))
    return;
  char buf[64];
  auto row = [&](const char* label, const char* fmt, auto... args) {
    std::snprintf(buf, sizeof buf, fmt, args...);
    tableRow(label, buf);
  };
  row("iteration", "%d", s->iteration);
  row("vertices", "%zu", s->positions.size());
  row("triangles", "%zu", s->triangles.size());
  // The snapshot's own flips; with a publish interval the history row also
  // counts those of iterations the UI was not shown.
  const HistoryRow* r = historyRow(history, s->iteration);
  if (r) {
    row("flips last iteration", "%zu", r->flips);
    row("iteration time", "%.2f ms", 1e3 * r->seconds);
  } else {
    row("flips last iteration", "%zu", s->flippedEdges.size());
    row("iteration time", "%s", "-");
  }
  row("energy", "%.10g", s->energy);
  row("energy ratio", "%.6f", m.energyRatio);
  row("min angle", "%.3f deg", m.angleMinDeg);
  row("max angle", "%.3f deg", m.angleMaxDeg);
  row("angles in [50, 70] deg", "%.2f%%", 100.0 * m.fracAngles50to70);
  row("min angle < 30 deg", "%.2f%% of triangles", 100.0 * m.fracMinAngleLt30);
  row("rho in [0.9, 1.1]", "%.2f%% of edges", 100.0 * m.fracCrossRatio09to11);
  ImGui::EndTable();
}

} // namespace vdt::ui
