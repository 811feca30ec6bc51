#pragma once
// Symbolic perturbation for Delaunay decisions in 3D, so that cospherical and
// coplanar-cocircular input (a regular grid: every cube's 8 corners are
// cospherical) still has one well-defined Delaunay tetrahedralisation, shared
// by every construction and by the flip repair.
//
// The rule (Edelsbrunner–Mücke's simulation of simplicity, in the form of
// Devillers & Teillaud, "Perturbations for Delaunay and weighted Delaunay 3D
// triangulations", 2011): each point p is lifted to |p|² + ε^(rank p), with
// rank the lexicographic (x, y, z) order of the points, the greatest point
// lifted most. The insphere determinant is linear in every lifted coordinate,
// so its perturbed sign is that of the first nonzero cofactor taken in
// decreasing rank: only orient3d calls, all exact. The rank depends on the
// coordinates alone, not on ids or insertion order, so every algorithm
// decides every tie the same way. orient3d itself is not perturbed: no flat
// tet can arise, and coplanar points on the hull are handled explicitly by
// the ghost rule below.
#include "core/exact/predicates.h"

#include <glm/vec3.hpp>

namespace vdt::predicates {

// Strict lexicographic order on (x, y, z): the rank of the perturbation.
inline bool lexicographicLess(const glm::dvec3& a, const glm::dvec3& b) {
  if (a.x != b.x)
    return a.x < b.x;
  if (a.y != b.y)
    return a.y < b.y;
  return a.z < b.z;
}

// For a positive tet (orient3d(a, b, c, d) > 0) and a point e distinct from
// its vertices: +1 if e is inside the perturbed circumsphere (the tet is in
// conflict with e), -1 if outside. Never 0. Equal to insphere() whenever
// that is nonzero. `perturbed`, when given, is set to whether the
// perturbation decided (the exact insphere was 0), so callers can count ties
// without a second evaluation.
// Inline, so that the filter (predicates_filters.h) is too: the scan of the
// 3D repair and the cavity search call this for every face they test.
inline int insphereSoS(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d,
                       const glm::dvec3& e, bool* perturbed = nullptr);

namespace detail {
// insphereSoS where the exact insphere is 0: the perturbation decides.
int insphereSymbolic(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d,
                     const glm::dvec3& e);
} // namespace detail

inline int insphereSoS(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d,
                       const glm::dvec3& e, bool* perturbed) {
  const int s = insphere(a, b, c, d, e);
  if (perturbed)
    *perturbed = s == 0;
  return s != 0 ? s : detail::insphereSymbolic(a, b, c, d, e);
}

// The conflict test of a ghost tet with finite face (a, b, c), ordered so that
// orient3d(a, b, c, q) > 0 for q beyond the hull face, and `inner` the apex
// of the finite tet on the other side of that face (orient3d(a, b, c, inner)
// < 0). +1 if q is strictly beyond the face, or coplanar with it and inside
// the (perturbed) circumcircle of abc; -1 otherwise. Never 0. The coplanar
// case is the limit of insphereSoS: it does not depend on which inner apex is
// passed (the cofactor of the apex vanishes when q is coplanar).
int ghostConflictSoS(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& inner,
                     const glm::dvec3& q);

} // namespace vdt::predicates
