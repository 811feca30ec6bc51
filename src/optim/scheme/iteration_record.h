#pragma once
// What one iteration of an optimiser did, and what one vertex of the thesis
// scheme did: the same fields in 2D and 3D, each dimension adding the
// details of its Delaunay repair.
#include "core/tet/flip_mark3.h"

#include <cstddef>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

namespace vdt {

struct IterationRecord {
  int iteration = 0;   // 1-based number of the iteration just done
  double energy = 0.0; // after the iteration
  double maxDisplacement = 0.0;
  std::size_t flips = 0;         // all the repair's flips
  double seconds = 0.0;          // wall time of the whole iteration
  double secondsEnergy = 0.0;    // energy + gradient evaluations
  double secondsMove = 0.0;      // direction, line search, inversion checks
  double secondsRepair = 0.0;    // flips, fallback, array rebuild
  int lineSearchTrials = 0;      // fast scheme
  std::size_t rejectedMoves = 0; // thesis scheme: moves skipped because they would invert a simplex
  double step = 0.0;             // thesis scheme: the step ε of this sweep
  bool cancelled = false;        // abandoned through the optimiser's cancel flag
};

struct IterationRecord2 : IterationRecord {
  std::vector<int> flippedEdges; // mesh edge indices flipped in this iteration
};

struct IterationRecord3 : IterationRecord {
  std::size_t flips23 = 0, flips32 = 0, flips44 = 0; // flips adds them up
  std::size_t stuckRepairs = 0; // Lawson repairs that got stuck, so the complex was rebuilt
  std::size_t stuckFaces = 0;   // illegal faces no flip could remove, over those repairs
  // Vertices whose step the repair took back: the flips after it made a tet
  // worse than the input's worst (the never-worse floor, never_worse3.cpp).
  std::size_t heldBack = 0;
  // The first kFlipMarksKept3 of the repair's flips, in the order made
  // (flip_mark3.h): what the window marks. A step the floor took back
  // takes its flips' marks back with it.
  std::vector<FlipMark3> flipMarks;
};

// Bytes a record holds beyond its own size (for the timeline's budget).
inline std::size_t recordBytes(const IterationRecord2& r) {
  return r.flippedEdges.capacity() * sizeof(int);
}
inline std::size_t recordBytes(const IterationRecord3& r) {
  return r.flipMarks.capacity() * sizeof(FlipMark3);
}

// One vertex of the thesis scheme, for stepping through an iteration.
template <class Vec, class Record> struct VertexStep {
  static constexpr std::uint32_t kNone = 0xffffffffu;
  std::uint32_t vertex = kNone; // the vertex visited (kNone: this is not a vertex step)
  Vec from{0.0}, to{0.0};       // its position before and after
  bool moved = false;           // false: zero gradient, or the move would invert a simplex
  Record repair;                // what the repair after this move did (flips, edges, rebuilds)
  // The mesh's energy after this step (move and flips) and the change it
  // made: a step shows its effect at once, not only at the sweep's end.
  double energy = 0.0, energyChange = 0.0;
  bool dragged = false;       // moved by hand (a drag in the window), not by the scheme
  bool iterationDone = false; // this vertex was the last of an iteration
  Record iteration;           // that iteration's record, when iterationDone
};

using VertexStep2 = VertexStep<glm::dvec2, IterationRecord2>;
using VertexStep3 = VertexStep<glm::dvec3, IterationRecord3>;

} // namespace vdt
