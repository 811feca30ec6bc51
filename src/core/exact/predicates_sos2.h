#pragma once
// Symbolic perturbation for 2D Delaunay decisions, the planar counterpart of
// predicates_sos.h: each point p is lifted to |p|² + ε^(rank p), rank being
// the lexicographic (x, y) order, the greatest point lifted most. Cocircular
// input (a square grid: every cell's four corners) then has exactly one
// Delaunay, and with constraints one constrained Delaunay, triangulation, and
// since the rank depends on the coordinates alone, every insertion order and
// every flip sequence reaches the same one.
#include <glm/vec2.hpp>

namespace vdt::predicates {

// Strict lexicographic order on (x, y): the rank of the perturbation.
inline bool lexicographicLess(const glm::dvec2& a, const glm::dvec2& b) {
  if (a.x != b.x)
    return a.x < b.x;
  return a.y < b.y;
}

// For a positive triangle (orient2d(a, b, c) > 0) and a point d distinct from
// its vertices: +1 if d is inside the perturbed circumcircle, -1 if outside.
// Never 0; equal to incircle() whenever that is nonzero.
int incircleSoS(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& d);

} // namespace vdt::predicates
