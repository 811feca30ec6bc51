#pragma once
// One 2D mesh state as plain arrays, with its per-triangle data: what the 2D
// renderer draws. The optimisation worker publishes it inside a Snapshot2
// (optim/worker/snapshot2.h); no OpenMesh, so readers never touch the
// optimiser's mesh.
#include "core/base/state_stamp.h"

#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <vector>

namespace vdt {

struct MeshState2 : StateStamp {
  // Geometry and connectivity.
  std::vector<glm::dvec2> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;    // counter-clockwise
  std::vector<char> fixed;                                // per vertex: boundary, never moves
  std::vector<std::array<std::uint32_t, 2>> flippedEdges; // vertex pairs flipped by the step shown
  // Per flipped edge: the energy its two triangles have over those of the
  // other diagonal of their quadrilateral, at the positions shown (what the
  // flip gained, as the mesh now stands); NaN where that quadrilateral is
  // not convex (a later flip changed it).
  std::vector<float> flipGain;

  // Per-triangle quantities for colouring and the inspector.
  std::vector<float> minAngleDeg;
  std::vector<float> energyRatio; // E_tri / 3Λ(π/3), in [0, 1]
  std::vector<float> radiusRatio; // 2r/R, in [0, 1]

  bool samePositions(const MeshState2& o) const { return positions == o.positions; }
  bool sameConnectivity(const MeshState2& o) const { return triangles == o.triangles; }
};

} // namespace vdt
