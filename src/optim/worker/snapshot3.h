#pragma once
// The 3D member of the snapshot family (snapshot.h) and its builder. Beside
// the mesh state, a 3D snapshot carries its quality report: the panels show
// it and the worker's history takes the min dihedral angle from it.
#include "core/tet/mesh_state3.h"
#include "core/tet/tet_complex.h"
#include "optim/report/evaluate3.h"
#include "optim/scheme/iteration_record.h"
#include "optim/worker/snapshot.h"

#include <atomic>
#include <cstddef>
#include <memory>

namespace vdt {

struct Snapshot3 : SnapshotOf<Snapshot3, MeshState3, IterationRecord3, VertexStep3> {
  Quality3 quality;         // the state's quality report (evaluate3)
  std::size_t vertices = 0; // in the triangulation (duplicates merged away are not)
  std::size_t boundaryVertices = 0;
};

using SnapshotPtr3 = std::shared_ptr<const Snapshot3>;

// The snapshot of a complex as it is (mesh, neighbours, per-tet values,
// quality report); the run's fields other than iteration and energy are left
// for the worker. A raised *cancel (may be null) cuts the work short: the
// snapshot is then incomplete and must be dropped.
Snapshot3 makeSnapshot3(const TetComplex& mesh, int iteration, double energy,
                        const std::atomic<bool>* cancel = nullptr);

} // namespace vdt
