#pragma once
// Exact geometric predicates for all finite double inputs (Shewchuk's
// adaptive-precision floating-point expansions, written from his 1997 paper:
// a fast floating-point filter with a proven error bound, and an exact
// expansion evaluation when the filter cannot decide).
//
// Every function returns the exact sign of its determinant: +1, 0 or -1.
// Degenerate configurations (0) are resolved by the callers' rules, e.g. the
// Delaunay code flips an edge only when the incircle test is strictly positive.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace vdt::predicates {

// +1 if a, b, c are in counter-clockwise order, -1 if clockwise, 0 if collinear.
int orient2d(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c);

// For a, b, c in counter-clockwise order: +1 if d lies strictly inside their
// circumcircle, -1 if strictly outside, 0 if cocircular. (Sign flips when
// a, b, c are clockwise.)
int incircle(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& d);

// Sign of det[a-d, b-d, c-d] (Shewchuk's convention): +1 if d lies below the
// plane through a, b, c, "below" being the side from which a, b, c appear
// clockwise. The tet complex calls (a, b, c, d) positively oriented when
// orient3d(a, b, c, d) > 0.
int orient3d(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d);

// Sign of the insphere determinant: for orient3d(a,b,c,d) > 0, +1 if e lies
// strictly inside the sphere through a, b, c, d, -1 outside, 0 cospherical.
int insphere(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d,
             const glm::dvec3& e);

} // namespace vdt::predicates
