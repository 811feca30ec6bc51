#include "ui/panels/panel_statistics3.h"

#include "ui/panels/panel_statistics.h"

namespace vdt::ui {

namespace {

void drawRepairRows(const Snapshot3& s) {
  if (s.iteration > 0) {
    const IterationRecord3& l = s.last;
    tableRowf("flips last iteration", "%zu", l.flips);
    tableRowf("  2-3 / 3-2 / 4-4", "%zu / %zu / %zu", l.flips23, l.flips32, l.flips44);
    if (l.stuckRepairs == 0)
      tableRowf("repair path", "%s", "flips");
    else if (s.domain) // a rebuild would fill the domain's holes
      tableRowf("repair path", "flips stuck: %zu faces kept", l.stuckFaces);
    else
      tableRowf("repair path", "%s", "flips stuck: rebuilt");
    if (l.stuckRepairs > 0)
      tableRowf("  stuck repairs", "%zu", l.stuckRepairs);
    tableRowf("max move", "%.3g", l.maxDisplacement);
    tableRowf("iteration time", "%.1f ms", 1e3 * l.seconds);
  } else {
    tableRowf("flips last iteration", "%s", "-");
  }
  const VertexStep3& v = s.vertexStep;
  drawVertexStepRows(v, s.verticesDone,
                     v.repair.stuckRepairs == 0 ? "moved"
                     : s.domain                 ? "moved, flips stuck"
                                                : "moved, flips stuck: rebuilt",
                     "tet");
}

void drawQualityRows(const Snapshot3& s, std::size_t shownTets) {
  const Quality3& q = s.quality;
  tableRowf("vertices", "%zu (%zu %s)", s.vertices, s.boundaryVertices, s.domain ? "boundary" : "hull");
  tableRowf("tets", "%zu", q.simplices);
  tableRowf("tets shown", "%zu", shownTets);
  drawEnergyRows(s.energy, q.energyRatio, "dihedral", q.dihedralMinDeg, q.dihedralMaxDeg);
  tableRowf("min dihedral < 10 deg", "%.2f%% of tets", 100.0 * q.fracMinDihedralLt10);
  tableRowf("min dihedral < 20 deg", "%.2f%% of tets", 100.0 * q.fracMinDihedralLt20);
  tableRowf("interior slivers", "%zu", q.interiorSlivers);
  tableRowf("Delaunay", "%s", q.delaunay ? "yes" : "NO");
  // Where flips got stuck in a domain the faces stay, counted (a constrained
  // Delaunay tetrahedralisation need not exist without extra vertices).
  if (s.domain || q.notDelaunayFaces > 0)
    tableRowf("faces not Delaunay", "%zu", q.notDelaunayFaces);
  if (q.inverted > 0)
    tableRowf("inverted tets", "%zu", q.inverted);
}

} // namespace

void drawStatisticsPanel3(const Snapshot3* s, bool hasScene, std::size_t shownTets,
                          std::span<const HistoryRow> history) {
  drawStatisticsTable("##stats3", s, hasScene ? "building the scene..." : "no scene loaded",
                      [&](const Snapshot3& snap) {
                        drawQualityRows(snap, shownTets);
                        drawRepairRows(snap);
                        // The history counts every iteration, also those the UI was not shown.
                        std::size_t rebuilt = 0;
                        for (const HistoryRow& r : history)
                          rebuilt += r.rebuilds > 0 ? 1 : 0;
                        if (!history.empty() && !snap.domain)
                          tableRowf("iterations rebuilt", "%zu of %zu", rebuilt, history.size());
                      });
}

} // namespace vdt::ui
