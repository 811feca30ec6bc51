#pragma once
// The selected tet of the 3D visualiser: its vertices, the 10 angles of the
// ideal hyperbolic 4-simplex over it (6 dihedral, 4 φ_i), its energy and
// energy ratio, the quality measures, and the energy gradient at each vertex
// (the app draws those as arrows), in the inspector frame of
// panel_inspector.h.
#include "optim/worker/snapshot3.h"
#include "ui/panels/ui_commands3.h"
#include "ui/widgets/panel_common.h"

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>

namespace vdt::ui {

struct TetInspection {
  bool valid = false; // false: no tet selected, or the index is out of range
  int tet = -1;
  std::array<std::uint32_t, 4> vertices{};
  std::array<glm::dvec3, 4> positions{};
  std::array<bool, 4> boundary{};      // on the hull (the mesh's boundary flags; false when it has none)
  std::array<double, 6> dihedralDeg{}; // at the edges 01, 02, 03, 12, 13, 23
  std::array<double, 4> phiDeg{};      // φ_i for the face opposite vertex i
  double energy = 0.0;
  double energyRatio = 0.0; // E / E_reg
  double minSine = 0.0, volumeLength = 0.0, radiusRatio = 0.0;
  std::array<glm::dvec3, 4> gradient{}; // dE/dp_i of this tet's energy
  // How much each of the 10 angles (6 dihedral, then 4 φ) pulls the
  // gradient: E = 4π²/3 − (π/3)·Σθ_k, so the gradient is −(π/3)·Σ∇θ_k, and
  // angle k's share is its term's component along the whole gradient,
  // divided by the gradient's squared length (the shares add up to 1; a
  // negative one pushes against the others). ∇θ_k by central differences.
  std::array<double, 10> pull{};
  int strongestPull = -1; // the angle with the largest share
};

// The numbers the panel shows for tet `tet` of the snapshot.
TetInspection inspectTet(const Snapshot3& s, int tet);

// Draws into the current window. Edits view.selectedTet (typed index; kept
// within [-1, tets - 1]) and view.showGradients; fieldRect, when given,
// receives the index field's rectangle. `s` may be null. Returns whether a
// tet was shown.
bool drawInspectorPanel3(const Snapshot3* s, ViewSettings3& view, ItemRect* fieldRect = nullptr);

} // namespace vdt::ui
