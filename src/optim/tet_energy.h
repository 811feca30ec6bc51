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
// opposite vertex i = 0..3.
std::array<double, 10> idealSimplexAngles(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                                          const glm::dvec3& p3);

double tetEnergy(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2, const glm::dvec3& p3);

struct TetEnergyGradient {
  double energy = 0.0;
  std::array<glm::dvec3, 4> grad; // dE/dp_i
};

TetEnergyGradient tetEnergyGradient(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                                    const glm::dvec3& p3);

} // namespace vdt
