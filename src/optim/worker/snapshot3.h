#pragma once
// An immutable copy of one 3D mesh state and its per-tet data: what the 3D
// optimisation thread publishes after each iteration and what the renderer
// and the panels read (the 3D counterpart of snapshot2.h). Plain arrays, no
// TetComplex, so readers never touch the optimiser's mesh.
//
// The bulky parts (mesh, neighbours, per-tet values, the iteration-0
// histogram) are held by shared pointers to const data: a snapshot can be
// re-published with new version numbers (a reset shows iteration 0 again) by
// copying a few pointers, never the mesh.
#include "core/tet/tet_mesh.h"
#include "optim/report/evaluate3.h"
#include "optim/scheme/optimizer3.h"

#include <cstddef>
#include <cstdint>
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

struct Snapshot3 {
  std::shared_ptr<const TetMesh> mesh; // never null in a published snapshot
  // mesh->tets' face neighbours, read off the optimiser's complex so that
  // the renderer need not match faces (never null in a published snapshot).
  std::shared_ptr<const TetNeighbours> neighbours;
  std::shared_ptr<const TetValues3> values; // never null in a published snapshot
  Quality3 quality;                         // the state's quality report (evaluate3)
  std::size_t vertices = 0;                 // in the triangulation (duplicates merged away are not)
  std::size_t boundaryVertices = 0;
  IterationRecord3 last; // the iteration that produced this state (zeros for iteration 0)
  // The thesis scheme's vertex step that produced this state (vertex ==
  // kNoVertex when it is an iteration's), and how many interior vertices
  // the current iteration has visited.
  VertexStep3 vertexStep;
  std::size_t verticesDone = 0;
  // The dihedral histogram of this run's iteration 0, for the overlay (null
  // when unknown).
  std::shared_ptr<const std::vector<std::size_t>> initialHistogram;

  // Where this state sits in the run.
  int iteration = 0;
  double energy = 0.0;
  // Bumped whenever the tets change (flips, a rebuild, a new scene) or the
  // positions do, so a renderer uploads only what changed since the last
  // frame. Compare for inequality: a reset may go back to older content.
  std::uint64_t connectivityVersion = 0;
  std::uint64_t positionsVersion = 0;
};

using SnapshotPtr3 = std::shared_ptr<const Snapshot3>;

} // namespace vdt
