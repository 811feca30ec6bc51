#include "core/exact/predicates_sos2.h"

#include "core/exact/predicates.h"

#include <algorithm>
#include <array>

namespace vdt::predicates {

int incircleSoS(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& d) {
  const int s = incircle(a, b, c, d);
  if (s != 0)
    return s;
  // The incircle determinant is linear in each lifted coordinate: its
  // perturbed sign is that of the cofactor of the highest-ranked point whose
  // cofactor is nonzero. Lifting d raises it above the circle's lifted plane:
  // outside. Lifting triangle vertex x tilts that plane up on x's side of the
  // opposite edge, so d is inside exactly when it lies on x's side: the sign
  // of the triangle with x replaced by d.
  std::array<const glm::dvec2*, 4> p{&a, &b, &c, &d};
  std::sort(p.begin(), p.end(),
            [](const glm::dvec2* x, const glm::dvec2* y) { return lexicographicLess(*x, *y); });
  for (int k = 3; k >= 0; --k) {
    const glm::dvec2* x = p[static_cast<std::size_t>(k)];
    int o = 0;
    if (x == &d)
      return -1;
    if (x == &a)
      o = orient2d(d, b, c);
    else if (x == &b)
      o = orient2d(a, d, c);
    else
      o = orient2d(a, b, d);
    if (o != 0)
      return o;
  }
  return -1; // unreachable: d's own cofactor is orient2d(a, b, c) != 0
}

} // namespace vdt::predicates
