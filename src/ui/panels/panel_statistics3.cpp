#include "ui/panels/panel_statistics3.h"

#include "ui/panels/panel_statistics.h"

namespace vdt::ui {

namespace {

void addRepairRows(StatisticsRows& rows, const Snapshot3& s) {
  if (s.iteration > 0) {
    const IterationRecord3& l = s.last;
    addRow(rows, "flips last iteration", "%zu", l.flips);
    addRow(rows, "  2-3 / 3-2 / 4-4", "%zu / %zu / %zu", l.flips23, l.flips32, l.flips44);
    if (l.stuckRepairs == 0)
      addRow(rows, "repair path", "%s", "flips");
    else if (s.domain) // a rebuild would fill the domain's holes
      addRow(rows, "repair path", "flips stuck: %zu faces kept", l.stuckFaces);
    else
      addRow(rows, "repair path", "%s", "flips stuck: rebuilt");
    if (l.stuckRepairs > 0)
      addRow(rows, "  stuck repairs", "%zu", l.stuckRepairs);
    addRow(rows, "max move", "%.3g", l.maxDisplacement);
    addMeasure(rows, "iteration time", "ms", "%.1f", 1e3 * l.seconds);
  } else {
    addRow(rows, "flips last iteration", "%s", "-");
  }
  const VertexStep3& v = s.vertexStep;
  addVertexStepRows(rows, v, s.verticesDone,
                    v.repair.stuckRepairs == 0 ? "moved"
                    : s.domain                 ? "moved, flips stuck"
                                               : "moved, flips stuck: rebuilt",
                    "tet");
}

void addQualityRows(StatisticsRows& rows, const Snapshot3& s, std::size_t shownTets) {
  const Quality3& q = s.quality;
  addRow(rows, "vertices", "%zu (%zu %s)", s.vertices, s.boundaryVertices, s.domain ? "boundary" : "hull");
  addRow(rows, "tets", "%zu", q.simplices);
  addRow(rows, "tets shown", "%zu", shownTets);
  addEnergyRows(rows, s.energy, q.energyRatio, "dihedral", q.dihedralMinDeg, q.dihedralMaxDeg);
  addRow(rows, "min dihedral < 10 deg", "%.2f%%", 100.0 * q.fracMinDihedralLt10);
  addRow(rows, "min dihedral < 20 deg", "%.2f%%", 100.0 * q.fracMinDihedralLt20);
  addRow(rows, "interior slivers", "%zu", q.interiorSlivers);
  addRow(rows, "Delaunay", "%s", q.delaunay ? "yes" : "NO");
  // Where flips got stuck in a domain the faces stay, counted (a constrained
  // Delaunay tetrahedralisation need not exist without extra vertices).
  if (s.domain || q.notDelaunayFaces > 0)
    addRow(rows, "faces not Delaunay", "%zu", q.notDelaunayFaces);
  if (q.inverted > 0)
    addRow(rows, "inverted tets", "%zu", q.inverted);
}

} // namespace

StatisticsRows statisticsRows3(const Snapshot3& s, std::size_t shownTets,
                               std::span<const HistoryRow> history) {
  StatisticsRows rows;
  addRow(rows, "iteration", "%d", s.iteration);
  addQualityRows(rows, s, shownTets);
  addRepairRows(rows, s);
  // The history counts every iteration, also those the UI was not shown.
  std::size_t rebuilt = 0;
  for (const HistoryRow& r : history)
    rebuilt += r.rebuilds > 0 ? 1 : 0;
  if (!history.empty() && !s.domain)
    addRow(rows, "iterations rebuilt", "%zu of %zu", rebuilt, history.size());
  return rows;
}

} // namespace vdt::ui
