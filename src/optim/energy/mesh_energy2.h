#pragma once
// The mesh energy E = Σ E_tri and its gradient with respect to every vertex
// (SPEC §1.2), evaluated in parallel over triangles. Results do not depend on
// the number of threads: per-triangle values go to arrays and are summed in a
// fixed order, so stepping in a GUI and running headless give the same mesh.
#include "optim/energy/triangle_soup.h"

#include <atomic>
#include <span>
#include <vector>

namespace vdt {

// Scratch space reused between evaluations (no allocation per iteration).
struct EnergyWorkspace2 {
  std::vector<double> faceEnergy;
  std::vector<glm::dvec2> cornerGrad; // 3 per triangle
  // When set and raised, evaluations skip their remaining blocks and return
  // a meaningless value at once: the caller checks the flag afterwards and
  // abandons the iteration (reset and close must not wait a whole evaluation).
  const std::atomic<bool>* cancel = nullptr;
  bool cancelled() const { return cancel && cancel->load(std::memory_order_relaxed); }
};

// Total energy at positions `pos` (same indexing as soup.pos).
double meshEnergy2(const TriangleSoup& soup, std::span<const glm::dvec2> pos, EnergyWorkspace2& ws);

// Total energy and its gradient (written to grad, sized to the vertex count).
double meshEnergyGradient2(const TriangleSoup& soup, std::span<const glm::dvec2> pos, EnergyWorkspace2& ws,
                           std::vector<glm::dvec2>& grad);

// True when every triangle is strictly positively oriented at `pos`
// (exact orient2d): the move inverted or flattened nothing.
bool allTrianglesPositive(const TriangleSoup& soup, std::span<const glm::dvec2> pos,
                          const std::atomic<bool>* cancel = nullptr);

// Σ of values in index order with Neumaier compensation.
double compensatedSum(std::span<const double> values);

} // namespace vdt
