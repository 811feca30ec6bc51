#pragma once
// One 3D mesh state as plain arrays, with its per-tet data: what the 3D
// renderer draws. The optimisation worker publishes it inside a Snapshot3
// (optim/worker/snapshot3.h). The bulky parts are held by shared pointers to
// const data, so a state can be published again (a reset shows iteration 0)
// by copying a few pointers, never the mesh.
#include "core/base/state_stamp.h"
#include "core/tet/flip_mark3.h"
#include "core/tet/tet_mesh.h"

#include <memory>
#include <vector>

namespace vdt {

// Per-tet quantities for colouring and the "worse than X" filter, in the
// order of TetMesh::tets.
struct TetValues3 {
  std::vector<double> minDihedralDeg; // smallest of the six dihedral angles: 0 flat, 70.53 regular
  std::vector<double> energyRatio;    // E_tet / E_reg, in [0, 1]
  std::vector<double> radiusRatio;    // 3r/R, in [0, 1]
};

struct MeshState3 : StateStamp {
  std::shared_ptr<const TetMesh> mesh; // never null in a published state
  // mesh->tets' face neighbours, read off the optimiser's complex so that
  // the renderer need not match faces (never null in a published state).
  std::shared_ptr<const TetNeighbours> neighbours;
  std::shared_ptr<const TetValues3> values; // never null in a published state
  // The flips of the step shown (at most kFlipMarksKept3; the record's
  // counters have them all), each by its edge and the energy it gained:
  // the window marks them. Small, so held by value.
  std::vector<FlipMark3> flips;

  bool samePositions(const MeshState3& o) const { return mesh == o.mesh || mesh->points == o.mesh->points; }
  bool sameConnectivity(const MeshState3& o) const { return mesh == o.mesh || mesh->tets == o.mesh->tets; }
};

} // namespace vdt
