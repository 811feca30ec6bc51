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
// Then, where the first target left at most a thousandth of the triangles
// below it, the target rises a degree at a time, up to raiseToDeg, and the
// same passes run again on a copy: with the lowest triangles past the first
// target, a higher one lets their neighbours move too. No rung lowers the
// smallest angle; the ladder stops where three rungs in a row did not raise
// it, and the copy is kept when it ends higher with no more triangles below
// the first target.
// Where a vertex of one of the triangles within a degree of the smallest
// angle cannot improve its star, it is moved through flips
// (moveThroughFlips in polish2.cpp: a vertex of degree 3).
#include "core/tri/mesh2.h"

#include <atomic>
#include <cstddef>

namespace vdt {

struct PolishOptions2 {
  double targetDeg = 30.0;  // triangles with an angle below it are worked on
  int rounds = 10;          // passes over them, while a pass changes something
  double raiseToDeg = 42.0; // the ladder's last target (no ladder below targetDeg + 1)
  bool throughFlips = true; // moveThroughFlips for the vertices that cannot move alone
};

struct PolishReport2 {
  double minAngleBefore = 0.0, minAngleAfter = 0.0;        // degrees
  std::size_t belowTargetBefore = 0, belowTargetAfter = 0; // below targetDeg
  double lastTargetDeg = 0.0; // the ladder's last rung that raised the smallest angle
  std::size_t moves = 0, flips = 0;
  int rounds = 0;
  double seconds = 0.0;
};

PolishReport2 polish2(Mesh2& mesh, const PolishOptions2& options = {},
                      const std::atomic<bool>* cancel = nullptr);

} // namespace vdt
