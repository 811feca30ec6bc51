#pragma once
// An immutable copy of one 2D mesh state and its per-element data: what the
// optimisation thread publishes after each iteration and what the renderer and
// the panels read. Plain arrays, no OpenMesh, so readers never touch the
// optimiser's mesh.
#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <memory>
#include <vector>

namespace vdt {

struct Snapshot2 {
  // Geometry and connectivity.
  std::vector<glm::dvec2> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;    // counter-clockwise
  std::vector<char> fixed;                                // per vertex: boundary, never moves
  std::vector<std::array<std::uint32_t, 2>> flippedEdges; // vertex pairs flipped in the last iteration

  // Per-triangle quantities for colouring and the inspector.
  std::vector<float> minAngleDeg;
  std::vector<float> energyRatio; // E_tri / 3Λ(π/3), in [0, 1]
  std::vector<float> radiusRatio; // 2r/R, in [0, 1]

  // Thesis scheme, stepping one vertex: the vertex just moved (-1: this
  // snapshot is not of a vertex step), its old and new position, and how many
  // vertices of the current iteration are done.
  int movedVertex = -1;
  glm::dvec2 movedFrom{0.0}, movedTo{0.0};
  int verticesDone = 0;

  // This run's iteration-0 state, for the panels' overlays when no frame
  // showed it (a fast run is ahead of the first frame); null in iteration 0
  // itself.
  std::shared_ptr<const Snapshot2> initial;

  // Where this state sits in the run.
  int iteration = 0;
  double energy = 0.0;
  // Bumped whenever triangles change (flips, a new scene) or positions
  // change, so a renderer uploads only what changed since the last frame.
  std::uint64_t connectivityVersion = 0;
  std::uint64_t positionsVersion = 0;
};

using SnapshotPtr2 = std::shared_ptr<const Snapshot2>;

} // namespace vdt
