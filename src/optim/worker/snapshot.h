#pragma once
// The snapshot family: an immutable copy of one state of the optimisation,
// what the worker publishes after each iteration (or vertex step) and what
// the renderer and the panels read. A snapshot is its dimension's mesh state
// (core/tri/mesh_state2.h, core/tet/mesh_state3.h: the arrays the renderer
// draws, with its iteration, energy and version stamps) plus what every
// dimension's run has: the record of the iteration and the vertex step that
// made it, and the run's iteration 0. Snapshot2 and Snapshot3 are the two
// members.
#include <cstddef>
#include <memory>

namespace vdt {

template <class Self, class State, class Record, class Step> struct SnapshotOf : State {
  // The iteration that produced this state, or the last whole one before a
  // vertex step (zeros for iteration 0).
  Record last;
  // The thesis scheme's vertex step that produced this state (vertex ==
  // Step::kNone when it is an iteration's), and how many interior vertices
  // the current iteration has visited.
  Step vertexStep;
  std::size_t verticesDone = 0;
  // This run's iteration-0 state, for the panels' overlays when no frame
  // showed it (a fast run is ahead of the first frame); null in iteration 0
  // itself.
  std::shared_ptr<const Self> initial;
};

} // namespace vdt
