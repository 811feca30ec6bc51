#pragma once
// The mesh energy E = Σ E_tet and its gradient with respect to every vertex
// (SPEC §1.3), evaluated in parallel over tets. Results do not depend on the
// number of threads: per-tet values go to arrays, energies are summed in tet
// order and corner gradients gathered per vertex in incidence order, so
// stepping in a GUI and running headless give the same mesh.
#include "optim/energy/tet_soup.h"

#include <atomic>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace vdt {

// Scratch space reused between evaluations (no allocation per iteration).
struct EnergyWorkspace3 {
  std::vector<double> tetEnergy;
  std::vector<glm::dvec3> cornerGrad; // 4 per tet
  // When set and raised, evaluations skip their remaining blocks and return
  // a meaningless value at once: the caller checks the flag afterwards and
  // abandons the iteration.
  const std::atomic<bool>* cancel = nullptr;
  bool cancelled() const { return cancel && cancel->load(std::memory_order_relaxed); }
};

// Total energy at positions `pos` (indexed by vertex id; at least
// soup.numVertices() entries).
double meshEnergy3(const TetSoup& soup, std::span<const glm::dvec3> pos, EnergyWorkspace3& ws);

// Total energy and its gradient (written to grad, sized to soup.numVertices();
// a vertex in no tet gets 0).
double meshEnergyGradient3(const TetSoup& soup, std::span<const glm::dvec3> pos, EnergyWorkspace3& ws,
                           std::vector<glm::dvec3>& grad);

// The energy of the tets around vertex v and its gradient at v (the thesis
// scheme moves one vertex at a time). Serial; same incidence order as above,
// so the value equals meshEnergyGradient3's grad[v] bit for bit.
struct StarEnergy3 {
  double energy = 0.0;
  glm::dvec3 grad{0.0};
};
StarEnergy3 vertexStarEnergy3(const TetSoup& soup, std::span<const glm::dvec3> pos, std::uint32_t v);

// True when every tet is strictly positively oriented at `pos` (exact
// orient3d): the move inverted or flattened nothing. A raised cancel flag
// makes it return false.
bool allTetsPositive(const TetSoup& soup, std::span<const glm::dvec3> pos,
                     const std::atomic<bool>* cancel = nullptr);

} // namespace vdt
