#pragma once
// The 3D member of the snapshot family (snapshot.h) and its builder. Beside
// the mesh state, a 3D snapshot carries its quality report: the panels show
// it and the worker's history takes the min dihedral angle from it.
#include "core/tet/mesh_state3.h"
#include "core/tet/tet_complex.h"
#include "optim/report/evaluate3.h"
#include "optim/scheme/iteration_record.h"
#include "optim/scheme/run_history.h"
#include "optim/worker/snapshot.h"

#include <atomic>
#include <cstddef>
#include <memory>

namespace vdt {

struct Snapshot3 : SnapshotOf<Snapshot3, MeshState3, IterationRecord3, VertexStep3> {
  // The complex as it is (mesh, neighbours, per-tet values, quality report)
  // with the flip marks of `shown`, the step on show (MeshState3::flips: each
  // flip's edge and the energy it gained, measured when it was made); the
  // run's fields other than iteration and energy are left for the worker. A
  // raised *cancel (may be null) cuts the work short: the snapshot is then
  // incomplete and must be dropped.
  static Snapshot3 of(const TetComplex& mesh, int iteration, double energy,
                      const IterationRecord3& shown = {}, const std::atomic<bool>* cancel = nullptr);
  // The history row of the iteration that left `mesh` as it is: the min
  // dihedral angle and the share of tets below 10° from the state's quality
  // report (evaluated here when no snapshot was built).
  static HistoryRow historyRow(const IterationRecord3& record, const TetComplex& mesh,
                               const Snapshot3* state);

  Quality3 quality;         // the state's quality report (evaluate3)
  std::size_t vertices = 0; // in the triangulation (duplicates merged away are not)
  std::size_t boundaryVertices = 0;
  // A file's mesh taken as it is (TetComplex::isDomain): stuck flips leave
  // faces not Delaunay instead of a rebuild.
  bool domain = false;
};

using SnapshotPtr3 = std::shared_ptr<const Snapshot3>;

} // namespace vdt
