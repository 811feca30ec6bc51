#pragma once
// --polish in 2D (issue 12): vertex moves for the worst triangles. Worst
// first, each free vertex of a triangle whose smallest angle is below the
// target is moved (towards the centroid of its neighbours, and along the
// numerical gradient of its star's smallest angle) when that raises the
// star's smallest angle, puts no more of its triangles below the target and
// inverts none (exact); then Lawson flips around it. A Delaunay flip never
// lowers the smaller of its two triangles' smallest angles, so the smallest
// angle over the mesh never falls, and, unlike in 3D, the mesh stays
// (constrained) Delaunay. Fixed vertices (boundary, constrained edges) stay.
#include "core/tri/mesh2.h"

#include <atomic>
#include <cstddef>

namespace vdt {

struct PolishOptions2 {
  double targetDeg = 30.0; // triangles with an angle below it are worked on
  int rounds = 10;         // passes over them, while a pass changes something
};

struct PolishReport2 {
  double minAngleBefore = 0.0, minAngleAfter = 0.0; // degrees
  std::size_t belowTargetBefore = 0, belowTargetAfter = 0;
  std::size_t moves = 0, flips = 0;
  int rounds = 0;
  double seconds = 0.0;
};

PolishReport2 polish2(Mesh2& mesh, const PolishOptions2& options = {},
                      const std::atomic<bool>* cancel = nullptr);

} // namespace vdt
