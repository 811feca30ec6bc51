#include "optim/energy/triangle_energy.h"

#include "optim/energy/lobachevsky.h"

#include <cmath>

namespace vdt {
namespace {

inline double cross2(const glm::dvec2& u, const glm::dvec2& v) {
  return u.x * v.y - u.y * v.x;
}
inline double dot2(const glm::dvec2& u, const glm::dvec2& v) {
  return u.x * v.x + u.y * v.y;
}

// Twice the signed area and the three interior angles, all from one cross product so that the angles of
// a nearly degenerate triangle still sum to π. atan2(|cross|, dot) (SPEC §1.2) keeps full relative accuracy
// for angles near 0 and near π, where acos of a normalised dot product would lose half the digits.
struct Shape {
  glm::dvec2 eAB, eBC, eCA; // b − a, c − b, a − c
  double cross;             // cross(b − a, c − a)
  double alpha, beta;       // angles at a and b
};

inline Shape shape(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  Shape s;
  s.eAB = b - a;
  s.eBC = c - b;
  s.eCA = a - c;
  s.cross = cross2(s.eCA, s.eAB);
  const double area2 = std::abs(s.cross);
  s.alpha = std::atan2(area2, -dot2(s.eAB, s.eCA));
  s.beta = std::atan2(area2, -dot2(s.eBC, s.eAB));
  return s;
}

// Λ(α) + Λ(β) + Λ(γ) with γ = π − α − β, so Λ(γ) = −Λ(α + β) (Λ is odd with period π): saves the third
// atan2, and when γ is the obtuse angle of a flat triangle it is taken from the accurately known α + β
// instead of from a value rounded next to π (where Λ′ is large).
inline double energyOf(const Shape& s) {
  return lobachevsky(s.alpha) + lobachevsky(s.beta) - lobachevsky(s.alpha + s.beta);
}

} // namespace

std::array<double, 3> triangleAngles(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  const Shape s = shape(a, b, c);
  const double gamma = std::atan2(std::abs(s.cross), -dot2(s.eCA, s.eBC));
  return {s.alpha, s.beta, gamma};
}

double triangleEnergy(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  const Shape s = shape(a, b, c);
  // A flat triangle (angles 0, 0, π) has E = 0; return it exactly rather than rounding noise.
  return s.cross == 0.0 ? 0.0 : energyOf(s);
}

TriangleEnergyGradient triangleEnergyGradient(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  TriangleEnergyGradient r;
  const Shape s = shape(a, b, c);
  if (s.cross == 0.0) {
    // Collinear or coincident points: E = 0, and E is not differentiable there (the one-sided gradients
    // are opposite, E ≥ 0 is a kink); 0 is the symmetric choice and keeps the optimiser finite.
    r.grad = {glm::dvec2(0.0), glm::dvec2(0.0), glm::dvec2(0.0)};
    return r;
  }
  r.energy = energyOf(s);

  // SPEC §1.2: dE/dA = (1/c)·log(b/a)·n_{AB→C} + (1/b)·log(c/a)·n_{AC→B}, and cyclically. With
  // m_X = n_X/|X| for each edge X (n pointing into the triangle) the three vertex gradients share the
  // three m's and the three logarithms. The unit normal of edge X is sign·rot90(X)/|X|, where rot90(x, y) =
  // (−y, x) and sign is the orientation (cyclic permutations of the vertices keep it).
  const double a2 = dot2(s.eBC, s.eBC);
  const double b2 = dot2(s.eCA, s.eCA);
  const double c2 = dot2(s.eAB, s.eAB);
  const double sign = std::copysign(1.0, s.cross);
  const glm::dvec2 mC = (sign / c2) * glm::dvec2(-s.eAB.y, s.eAB.x); // n_{AB→C}/c
  const glm::dvec2 mA = (sign / a2) * glm::dvec2(-s.eBC.y, s.eBC.x); // n_{BC→A}/a
  const glm::dvec2 mB = (sign / b2) * glm::dvec2(-s.eCA.y, s.eCA.x); // n_{CA→B}/b
  // Three logarithms of ratios rather than two and a difference: on a needle two of the logs are large
  // and nearly equal, and their difference (multiplied by 1/|short edge|) would lose ~10 bits.
  const double logBA = 0.5 * std::log(b2 / a2); // log(b/a)
  const double logCA = 0.5 * std::log(c2 / a2); // log(c/a)
  const double logCB = 0.5 * std::log(c2 / b2); // log(c/b)
  r.grad[0] = logBA * mC + logCA * mB;
  r.grad[1] = logCB * mA - logBA * mC;
  r.grad[2] = -logCA * mB - logCB * mA;
  return r;
}

} // namespace vdt
