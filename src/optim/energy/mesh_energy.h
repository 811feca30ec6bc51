#pragma once
// The mesh energy E = Σ over the elements (triangles in 2D, SPEC §1.2; tets in
// 3D, SPEC §1.3) and its gradient with respect to every vertex, evaluated in
// parallel: one evaluation for both dimensions (mesh_energy_driver.h), over a
// per-element Kernel that each dimension provides (MeshEnergy2 in
// mesh_energy2.h, MeshEnergy3 in mesh_energy3.h). Results do not depend on
// the number of threads: per-element values go to arrays, energies are summed
// in element order and corner gradients gathered per vertex in incidence
// order, so stepping in a GUI and running headless give the same mesh.
//
// A Kernel has
//   Soup, Vec, Element, kCorners as SimplexKernel below gives them;
//   kElementGrain, kVertexGrain  parallel block sizes over elements, vertices;
//   elements(soup)               the soup's elements, kCorners vertex ids each;
//   energy(pos, e), energyGradient(pos, e), positive(pos, e)
//                                element e's energy, its energy and gradient
//                                (.energy, .grad[k] for corner k), and
//                                whether it is strictly positively oriented.
// The soup has numVertices(), incStart and incCorner (corner_incidence.h).
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace vdt {

// Scratch space reused between evaluations (no allocation per iteration).
template <class Vec> struct EnergyWorkspace {
  std::vector<double> elementEnergy;
  std::vector<Vec> cornerGrad; // one per corner of each element
  // When set and raised, evaluations skip their remaining blocks and return
  // a meaningless value at once: the caller checks the flag afterwards and
  // abandons the iteration (reset and close must not wait a whole evaluation).
  const std::atomic<bool>* cancel = nullptr;
  bool cancelled() const { return cancel && cancel->load(std::memory_order_relaxed); }
};

// Σ of values in index order with Neumaier compensation.
double compensatedSum(std::span<const double> values);

// The types a kernel over the simplices of SoupT (K vertex ids each) with
// positions of type VecT works with.
template <class SoupT, class VecT, std::size_t K> struct SimplexKernel {
  using Soup = SoupT;
  using Vec = VecT;
  using Element = std::array<std::uint32_t, K>;
  static constexpr std::size_t kCorners = K;
};

template <class Kernel> struct MeshEnergy {
  using Soup = typename Kernel::Soup;
  using Vec = typename Kernel::Vec;
  using Workspace = EnergyWorkspace<Vec>;

  // Total energy at positions `pos` (indexed by vertex id; at least
  // soup.numVertices() entries).
  static double energy(const Soup& soup, std::span<const Vec> pos, Workspace& ws);
  // Total energy and its gradient (written to grad, sized to
  // soup.numVertices(); a vertex in no element gets 0).
  static double energyGradient(const Soup& soup, std::span<const Vec> pos, Workspace& ws,
                               std::vector<Vec>& grad);
  // True when every element is strictly positively oriented at `pos` (exact
  // predicates): the move inverted or flattened nothing. A raised cancel
  // flag makes it return false.
  static bool allPositive(const Soup& soup, std::span<const Vec> pos,
                          const std::atomic<bool>* cancel = nullptr);
  // The same for the listed elements only (indices into the soup).
  static bool positiveAmong(const Soup& soup, std::span<const Vec> pos,
                            std::span<const std::uint32_t> elements);
};

} // namespace vdt
