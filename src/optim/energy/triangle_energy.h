#pragma once
// Energy of a triangle: the volume of the ideal hyperbolic tetrahedron over it,
// E = Λ(α) + Λ(β) + Λ(γ) (SPEC §1.2), and its analytic gradient.
#include <array>
#include <glm/vec2.hpp>

namespace vdt {

// 3Λ(π/3), the equilateral triangle's energy, the maximum.
inline constexpr double kTriangleEnergyMax = 1.014941606409653625;

// Interior angles at a, b, c (radians), computed as atan2(|cross|, dot) so that
// they stay accurate on nearly degenerate triangles. Orientation-independent.
std::array<double, 3> triangleAngles(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c);

// 0 exactly for collinear or coincident points (the limit of a flattening triangle).
double triangleEnergy(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c);

struct TriangleEnergyGradient {
  double energy = 0.0;
  std::array<glm::dvec2, 3> grad; // dE/da, dE/db, dE/dc
};

// Energy and gradient with respect to each vertex (SPEC §1.2). Independent of
// orientation; the three gradients sum to zero. For a degenerate triangle (zero
// area) E has a kink (E ≥ 0, the one-sided gradients are opposite): the result
// is E = 0 and a zero gradient, finite, but callers should not rely on it.
TriangleEnergyGradient triangleEnergyGradient(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c);

} // namespace vdt
