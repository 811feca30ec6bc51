#pragma once
// Exact geometric predicates for finite double inputs (Shewchuk's
// adaptive-precision floating-point expansions, written from his 1997 paper:
// a fast floating-point filter with a proven error bound, and an exact
// expansion evaluation when the filter cannot decide).
//
// Every function returns the exact sign of its determinant: +1, 0 or -1.
// Degenerate configurations (0) are resolved by the callers' rules, e.g. the
// Delaunay code flips an edge only when the incircle test is strictly positive.
//
// Exactness guarantee. For finite inputs, in the default round-to-nearest
// mode, the sign is proven exact in either of these cases:
//  (a) every coordinate is 0 or has a magnitude in
//        orient2d  [2^-450, 2^500]   (about [3.5e-136, 3.2e150])
//        orient3d  [2^-280, 2^335]   (about [5.2e-85,  7.0e100])
//        incircle  [2^-200, 2^250]   (about [6.2e-61,  1.8e75])
//        insphere  [2^-150, 2^200]   (about [7.0e-46,  1.6e60]);
//  (b) at any magnitude, subnormal up to DBL_MAX, the nonzero coordinate
//      magnitudes of the call lie within a factor 2^S of each other:
//        S = 390 (orient2d), 220 (orient3d), 135 (incircle), 85 (insphere).
// Large coordinates never overflow (the exact stage rescales by a power of
// two) and uniformly tiny ones never underflow, which is what (b) says.
// Outside both cases, i.e. when one call mixes wildly different magnitudes
// (say 1e-80 and 1e+10 in one insphere call), products can underflow and the
// sign is not guaranteed. NaN or infinite inputs give an unspecified sign.
//
// Cost: the filter is a few dozen flops with no allocation. The exact stage
// runs only for nearly or exactly degenerate inputs and uses fixed-size stack
// buffers: under 10 KB for orient2d, orient3d and incircle, about 120 KB for
// insphere. All functions are pure and thread-safe (no global state). They
// need round-to-nearest: do not call them inside a scope that changes the
// FPU rounding mode (such as CGAL's interval-arithmetic protectors).
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace vdt::predicates {

// +1 if a, b, c are in counter-clockwise order, -1 if clockwise, 0 if collinear.
inline int orient2d(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c);

// For a, b, c in counter-clockwise order: +1 if d lies strictly inside their
// circumcircle, -1 if strictly outside, 0 if cocircular. (Sign flips when
// a, b, c are clockwise.)
inline int incircle(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& d);

// Sign of det[a-d, b-d, c-d] (Shewchuk's convention): +1 if d lies below the
// plane through a, b, c, "below" being the side from which a, b, c appear
// clockwise. The tet complex calls (a, b, c, d) positively oriented when
// orient3d(a, b, c, d) > 0.
inline int orient3d(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d);

// Sign of the insphere determinant: for orient3d(a,b,c,d) > 0, +1 if e lies
// strictly inside the sphere through a, b, c, d, -1 outside, 0 cospherical.
inline int insphere(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d,
                    const glm::dvec3& e);

} // namespace vdt::predicates

// The definitions: the filters inline, the rest out of line.
#include "core/exact/predicates_filters.h"
