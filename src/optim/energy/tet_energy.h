#pragma once
// Energy of a tetrahedron: the volume of the ideal hyperbolic 4-simplex over it
// (SPEC §1.3), E = 4π²/3 − (π/3)·Σ of its 10 dihedral angles, in the atan2 form
// that stays accurate on slivers, and its analytic gradient.
#include <array>
#include <glm/vec3.hpp>

namespace vdt {

// The regular tetrahedron's energy, the strict maximum.
inline constexpr double kTetEnergyMax = 0.26889566016931122547;

// The 10 angles of the ideal 4-simplex: the 6 dihedral angles of the tet, in
// the edge order (01, 02, 03, 12, 13, 23), then the 4 angles φ_i for the faces
// opposite vertex i = 0..3. The dihedral angles are accurate to ~1e-15 even on
// slivers; the φ_i of a tet of relative thickness ε are individually
// ill-conditioned (the circumcentre is) and carry errors ~1e-16/ε, which cancel
// in the energy. For a flat tet the limiting values (0 or π) are returned.
std::array<double, 10> idealSimplexAngles(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                                          const glm::dvec3& p3);

// E ≥ 0, accurate to ~1e-15 absolute for every shape; independent of vertex
// order and orientation, invariant under similarities. A tet whose volume is
// zero, or below the rounding error of its own computation (|6V| < 16·2^-52 ×
// the product of the edge lengths entering it), gets E = 0, the limit.
double tetEnergy(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2, const glm::dvec3& p3);

struct TetEnergyGradient {
  double energy = 0.0;
  std::array<glm::dvec3, 4> grad; // dE/dp_i
};

// Energy and its analytic gradient (reverse-mode derivative of the atan2
// forms, see tet_energy.cpp). On a tet of relative thickness ε the gradient's
// error is ~1e-14/ε times 1/L (L its longest edge); for a flat tet (as for
// tetEnergy) E = 0 and the gradient is zero, the symmetric choice at the kink.
TetEnergyGradient tetEnergyGradient(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                                    const glm::dvec3& p3);

} // namespace vdt
