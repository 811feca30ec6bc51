#pragma once
// The vertex move of --polish, one piece for 2D and 3D (polish2.cpp,
// polish3.cpp): from p0, a few trial positions (towards the centroid of the
// vertex's neighbours, and along the numerical gradient of its star's worst
// grade at fractions of the neighbours' mean distance); the best trial is
// kept when it raises the star's worst grade and puts no more of the star's
// elements below the target. The grade is the caller's: the smallest angle
// in 2D, the smallest dihedral sine in 3D, with `valid` false when an
// element inverts (exact) or leaves the floor.
#include <glm/geometric.hpp>
#include <optional>

namespace vdt {

struct StarGrade {
  double lowest = 1e300; // the star's worst element's grade (higher is better)
  int below = 0;         // its elements below the target
  bool valid = true;     // none inverted, none outside the floor
};

template <class Vec, class GradeAt>
std::optional<Vec> betterPosition(const Vec& p0, const Vec& centroid, double length, GradeAt&& gradeAt) {
  const StarGrade q0 = gradeAt(p0);
  // One-sided differences: the worst element can change within a step; the
  // trials below only try.
  const double h = 1e-4 * length;
  Vec g(0.0);
  for (int axis = 0; axis < Vec::length(); ++axis) {
    Vec p = p0;
    p[axis] += h;
    const StarGrade q = gradeAt(p);
    g[axis] = q.valid ? (q.lowest - q0.lowest) / h : 0.0;
  }
  double best = q0.lowest;
  std::optional<Vec> bestPoint;
  auto consider = [&](const Vec& p) {
    const StarGrade q = gradeAt(p);
    if (q.valid && q.below <= q0.below && q.lowest > best) {
      best = q.lowest;
      bestPoint = p;
    }
  };
  for (double f : {1.0, 0.5, 0.25})
    consider(p0 + f * (centroid - p0));
  if (const double gl = glm::length(g); gl > 0.0)
    for (double f : {0.2, 0.1, 0.05, 0.02, 0.005})
      consider(p0 + (f * length / gl) * g);
  return bestPoint;
}

} // namespace vdt
