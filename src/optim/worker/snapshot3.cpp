#include "optim/worker/snapshot3.h"

#include "optim/energy/tet_energy.h" // kTetEnergyMax

namespace vdt {

Snapshot3 Snapshot3::of(const TetComplex& complex, int iteration, double energy,
                        const IterationRecord3& shown, const std::atomic<bool>* cancel) {
  if (cancel && cancel->load(std::memory_order_relaxed))
    return {};
  auto mesh = std::make_shared<TetMesh>(complex.toTetMesh());
  // One pass gives the summary and the per-tet values to colour by, in the
  // order of mesh->tets (finite tets in slot order).
  TetResults3 perTet;
  Quality3 e = evaluate3(complex, &perTet, cancel);
  if (cancel && cancel->load(std::memory_order_relaxed))
    return {};
  auto values = std::make_shared<TetValues3>();
  const std::size_t m = perTet.quality.size();
  values->minDihedralDeg.resize(m);
  values->radiusRatio.resize(m);
  values->energyRatio.resize(m);
  for (std::size_t t = 0; t < m; ++t) {
    values->minDihedralDeg[t] = perTet.quality[t].minDihedralDeg;
    values->radiusRatio[t] = perTet.quality[t].radiusRatio;
    values->energyRatio[t] = perTet.energy[t] / kTetEnergyMax;
  }

  Snapshot3 s;
  s.quality = std::move(e);
  s.domain = complex.isDomain();
  for (VertexId v = 0; v < complex.vertexCount(); ++v) {
    if (complex.vertexTet(v) == kNoTet)
      continue;
    ++s.vertices;
    s.boundaryVertices += complex.isOnHull(v) ? 1 : 0;
  }
  s.mesh = std::move(mesh);
  s.neighbours = std::make_shared<const TetNeighbours>(complex.finiteNeighbours());
  s.values = std::move(values);
  // The marks name vertices; a rebuild keeps their ids (Optimizer3::rebuild).
  for (const FlipMark3& f : shown.flipMarks)
    if (f.edge[0] < complex.vertexCount() && f.edge[1] < complex.vertexCount())
      s.flips.push_back(f);
  s.iteration = iteration;
  s.energy = energy;
  return s;
}

HistoryRow Snapshot3::historyRow(const IterationRecord3& record, const TetComplex& mesh,
                                 const Snapshot3* state) {
  // A domain's stuck repairs keep their illegal faces: no rebuild.
  HistoryRow row = vdt::historyRow(record, mesh.isDomain() ? 0 : record.stuckRepairs);
  const Quality3 q = state ? state->quality : evaluate3(mesh);
  row.minAngleDeg = q.dihedralMinDeg;
  row.fracMinAngleLt10 = q.fracMinDihedralLt10;
  return row;
}

} // namespace vdt
