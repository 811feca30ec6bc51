#pragma once
// Structural and geometric validity of a finite 2D Delaunay triangulation,
// for tests and debug runs. Everything but the area sum is decided exactly.
#include "core/tri/mesh2.h"

#include <string>

namespace vdt {

struct Validation2 {
  bool valid = true;   // everything below holds
  std::string problem; // the first violation found, for a readable failure
  std::size_t nonDelaunayEdges = 0;
  std::size_t nonPositiveTriangles = 0;
};

// Checks: half-edge consistency (opposite/next/prev/face links, triangles);
// every triangle positively oriented (exact orient2d); one boundary loop whose
// vertices are exactly the points on the convex hull of all vertices
// (collinear hull points included); Euler characteristic of a disk; the
// triangle areas sum to the hull area (relative 1e-9, the only rounding
// tolerance, since areas are sums of products); and, when requireDelaunay,
// every interior edge locally Delaunay (exact incircle <= 0).
Validation2 validate2(const Mesh2& mesh, bool requireDelaunay = true);

} // namespace vdt
