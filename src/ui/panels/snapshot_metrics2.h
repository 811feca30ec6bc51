#pragma once
// Quantities the panels show, computed from a Snapshot2 alone (the panels
// never see the optimiser's mesh). Definitions follow the quality report of
// SPEC §3 (optim/evaluate2), so the panel agrees with `vdt eval`.
#include "optim/worker/snapshot2.h"

#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <span>
#include <vector>

namespace vdt::ui {

struct SnapshotMetrics2 {
  std::vector<double> anglesDeg;   // 3 per triangle, in triangle order
  std::vector<double> crossRatios; // one per interior edge (SPEC §1.2)
  double angleMinDeg = 0.0, angleMaxDeg = 0.0;
  double fracAngles50to70 = 0.0;     // of all angles, [50°, 70°]
  double fracMinAngleLt30 = 0.0;     // of triangles
  double fracCrossRatio09to11 = 0.0; // of interior edges, [0.9, 1.1]
  double energyRatio = 0.0;          // energy / (triangles · 3Λ(π/3))
};

SnapshotMetrics2 computeMetrics2(const Snapshot2& s);

// ρ of every interior edge of the snapshot's triangles. Each edge is seen
// from the triangle on its left: for counter-clockwise (a, b, c), edge ab has
// C = c on its left and D the apex of the triangle on (b, a). ρ is the same
// whichever of the two triangles is taken as the first (swapping A↔B and
// C↔D together leaves it unchanged). Edges with one triangle are skipped.
std::vector<double> snapshotCrossRatios(std::span<const glm::dvec2> positions,
                                        std::span<const std::array<std::uint32_t, 3>> triangles);

// One triangle, as the inspector shows it and the app draws its gradients.
struct TriangleInspection {
  bool valid = false; // false: index out of range
  std::array<std::uint32_t, 3> vertices{};
  std::array<glm::dvec2, 3> positions{};
  std::array<bool, 3> fixed{};
  std::array<double, 3> anglesDeg{};
  std::array<double, 3> lambda{};       // Λ of each angle (SPEC §1.1)
  double energy = 0.0;                  // Λ(α) + Λ(β) + Λ(γ)
  double energyRatio = 0.0;             // energy / 3Λ(π/3)
  std::array<glm::dvec2, 3> gradient{}; // dE/d(vertex), SPEC §1.2
};

TriangleInspection inspectTriangle(const Snapshot2& s, int triangle);

} // namespace vdt::ui
