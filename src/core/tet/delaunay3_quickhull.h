#pragma once
// The thesis' construction (its Algorithm 1): lift the points to the
// paraboloid w = x² + y² + z² in 4D and build their convex hull by QuickHull
// (initial simplex, outside sets, farthest point, visible set, horizon
// ridges, new facets); the lower facets, projected back, are the Delaunay
// tets. A symbolic point at w = +∞ closes the hull: the facets through it are
// exactly the ghost tets of TetComplex, so the hull is stored in the same
// complex and needs no separate "keep the lower facets" pass.
//
// Visibility in 4D is decided exactly: a lower facet is visible from a lifted
// point iff the point is inside the facet's circumsphere (insphereSoS), and a
// facet through the infinite point iff ghostConflictSoS. Same perturbation as
// the incremental construction, so both give identical tets on any input.
#include "core/tet/delaunay3.h"

namespace vdt {

// Points must be distinct (delaunay3() merges duplicates before calling).
// Throws InputError for fewer than 4 points or all points coplanar.
TetComplex quickhullDelaunay3(std::span<const glm::dvec3> points, Delaunay3Stats* stats = nullptr);

} // namespace vdt
