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
  // Points equal to one inserted before them, with that vertex: (point,
  // vertex), in insertion order. Neither appears in the other's place.
  std::vector<std::array<Id, 2>> duplicates;

  bool isGhost(const Triangle& t) const { return t.v[0] == ghost || t.v[1] == ghost || t.v[2] == ghost; }
};

struct Delaunay2Stats;

// Inserts the points in their order (points 0, 1, 2 not collinear) with
// Lawson flips: a point strictly inside a triangle splits it, a point exactly
// on an edge splits the edge, and an edge is flipped only when the opposite
// point is strictly inside the circle (the open half-plane outside a hull
// edge for a ghost), so degenerate input gives no zero-area triangle. A
// point equal to one inserted before it is found at that vertex by the walk
// and only recorded (Triangulation2::duplicates): no pass sorting the input
// to find duplicates first. The caller gives the points in insertion order
// (delaunay2: BRIO + Hilbert), so that the walk's and the flips' point reads
// follow the triangles' memory order instead of the input's.
Triangulation2 triangulate2(std::span<const glm::dvec2> points, Delaunay2Stats& stats);

} // namespace vdt
