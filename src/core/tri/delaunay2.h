#pragma once
// Incremental 2D Delaunay triangulation (triangulation2.h), delivered as the
// OpenMesh half-edge mesh.
#include "core/tri/mesh2.h"

#include <cstdint>
#include <glm/vec2.hpp>
#include <span>
#include <vector>

namespace vdt {

struct Delaunay2Stats {
  std::size_t inputPoints = 0;
  std::size_t duplicates = 0; // points merged into an earlier identical one
  std::size_t flips = 0;      // Lawson flips during insertion
  std::size_t walkSteps = 0;  // faces visited by point location
  std::size_t edgeSplits = 0; // points that landed exactly on an edge
  // Wall time of the construction on flat arrays (spatial sort included)
  // and of filling the half-edge mesh from them (issue 14: the fill is what
  // CGAL's construction does not pay).
  double secondsBuild = 0, secondsFill = 0;
};

struct Delaunay2Result {
  Mesh2 mesh;
  // For each input point, the mesh vertex that represents it (duplicates share
  // the vertex of their first occurrence). Vertex order follows first
  // occurrence in the input.
  std::vector<std::uint32_t> vertexOfInput;
  Delaunay2Stats stats;
};

// The Delaunay triangulation of the points. The enclosing triangle of the
// thesis' method is taken infinitely large: a single vertex at infinity whose
// "ghost" triangles close the mesh into a sphere, with predicates on them
// decided symbolically. A finite enclosing triangle can leave a non-convex
// hull or break ties wrongly near it; the symbolic one cannot. Degenerate
// input (cocircular, collinear, grids) is decided by exact predicates: an edge
// is flipped only when the opposite point is strictly inside the circle, and a
// point exactly on an edge splits the edge, so no zero-area triangle appears.
// Throws InputError for fewer than 3 distinct points or all points collinear.
Delaunay2Result delaunay2(std::span<const glm::dvec2> points, std::uint64_t seed = 0x5eed);
// The same into `mesh` (emptied first), built where it is: OpenMesh 9's
// meshes have no move, so a result's mesh moved into place is a copy (at
// 10^6 points a tenth of the construction). vertexOfInput, when given,
// receives Delaunay2Result's.
Delaunay2Stats delaunay2Into(std::span<const glm::dvec2> points, Mesh2& mesh,
                             std::vector<std::uint32_t>* vertexOfInput = nullptr,
                             std::uint64_t seed = 0x5eed);

} // namespace vdt
