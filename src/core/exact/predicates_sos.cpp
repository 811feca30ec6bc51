#include "core/exact/predicates_sos.h"

#include "core/exact/predicates.h"

#include <algorithm>
#include <array>

namespace vdt::predicates {

int detail::insphereSymbolic(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                             const glm::dvec3& d, const glm::dvec3& e) {
  // Perturbed: sign of Σ ε^(rank i) · cofactor_i, decided by the cofactor of
  // the highest-ranked point whose cofactor is nonzero. Lifting e raises it
  // above the sphere's lifted hyperplane: outside. Lifting tet vertex i tilts
  // that hyperplane up on vertex i's side of the opposite face, so e is
  // inside exactly when it lies on vertex i's side: the sign of the tet with
  // vertex i replaced by e.
  std::array<const glm::dvec3*, 5> p{&a, &b, &c, &d, &e};
  std::sort(p.begin(), p.end(),
            [](const glm::dvec3* x, const glm::dvec3* y) { return lexicographicLess(*x, *y); });
  for (int k = 4; k >= 0; --k) {
    const glm::dvec3* x = p[k];
    int o = 0;
    if (x == &e)
      return -1;
    if (x == &a)
      o = orient3d(e, b, c, d);
    else if (x == &b)
      o = orient3d(a, e, c, d);
    else if (x == &c)
      o = orient3d(a, b, e, d);
    else
      o = orient3d(a, b, c, e);
    if (o != 0)
      return o;
  }
  return -1; // unreachable: e's own cofactor is orient3d(a, b, c, d) != 0
}

int ghostConflictSoS(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& inner,
                     const glm::dvec3& q) {
  const int o = orient3d(a, b, c, q);
  if (o != 0)
    return o;
  // q is in the plane of the hull face. Every sphere through a, b, c meets
  // that plane in the circumcircle of abc, so the finite tet (b, a, c, inner),
  // positive by the precondition, answers "inside the circumcircle" exactly,
  // perturbation included.
  return insphereSoS(b, a, c, inner, q);
}

} // namespace vdt::predicates
