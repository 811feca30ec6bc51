#pragma once
// The incremental 2D Delaunay construction on flat arrays (issue 14: the
// half-edge mesh made the construction 2.8x slower than CGAL's). Triangles
// store their three vertices counter-clockwise and, for each vertex i, the
// triangle across the edge opposite it (v[i+1], v[i+2]); a vertex at
// infinity closes the hull with ghost triangles, as in the thesis' method
// with its enclosing triangle taken infinitely large. delaunay2() builds
// here and fills the OpenMesh mesh once (mesh2_from_triangulation.h).
#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <span>
#include <vector>

namespace vdt {

struct Triangulation2 {
  using Id = std::uint32_t;
  struct Triangle {
    std::array<Id, 3> v; // counter-clockwise; a ghost has the vertex at infinity
    std::array<Id, 3> n; // n[i]: the triangle across edge (v[i+1], v[i+2])
  };
  Id ghost = 0; // the vertex at infinity: the number of points
  std::vector<Triangle> triangles;

  bool isGhost(const Triangle& t) const { return t.v[0] == ghost || t.v[1] == ghost || t.v[2] == ghost; }
};

struct Delaunay2Stats;

// Inserts the points in `order` (order[0..2] not collinear) with Lawson
// flips: a point strictly inside a triangle splits it, a point exactly on an
// edge splits the edge, and an edge is flipped only when the opposite point
// is strictly inside the circle (the open half-plane outside a hull edge for
// a ghost), so degenerate input gives no zero-area triangle. Points equal to
// an earlier one are skipped (delaunay2 merges them first).
Triangulation2 triangulate2(std::span<const glm::dvec2> points, std::span<const std::uint32_t> order,
                            Delaunay2Stats& stats);

} // namespace vdt
