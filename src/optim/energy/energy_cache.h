#pragma once
// E and ∇E again after a change that touched few elements (issue 14: one
// iteration should cost little more than one energy pass). The fast scheme
// evaluates E and ∇E at its accepted trial; the Delaunay repair then flips a
// few percent of the elements, and the next iteration starts from the same
// positions. Evaluating everything again would cost two more passes; the
// cache keeps each element's energy and corner gradients under the element's
// key (its face in 2D, its complex slot in 3D: flips leave the others' keys
// alone) and recomputes only the elements whose vertex tuple is new or one
// of whose vertices moved.
//
// The result is bit for bit what MeshEnergy<Kernel>::energyGradient gives
// on the same soup and positions: an element's values are a function of its
// tuple and its vertices' positions alone (the kernels are compiled once, in
// their own files), the energies are summed in the soup's element order and
// the corner gradients gathered in its incidence order, as there. It needs
// no invalidation: every call compares the soup and the positions with what
// its values were computed for, so any change made by other means (a
// dragged vertex, a restart, a complex restored from a copy) is found.
//
// The Kernel (mesh_energy.h) also gives key(soup, e): strictly increasing
// in e, below 2^32. A call with the soup of the last call (the same
// connectivityStamp: its connectivity was not rebuilt since) at the same
// positions returns the last result without comparing the elements.
#include "optim/energy/mesh_energy.h"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace vdt {

template <class Kernel> class EnergyGradientCache {
public:
  using Soup = typename Kernel::Soup;
  using Vec = typename Kernel::Vec;
  using Element = typename Kernel::Element;

  // E at pos over the soup's elements and its gradient (grad sized to
  // soup.numVertices()). A raised cancel flag gives a meaningless value
  // and forgets the cache (the caller checks the flag).
  double energyGradient(const Soup& soup, std::span<const Vec> pos, std::vector<Vec>& grad,
                        const std::atomic<bool>* cancel = nullptr);

  // Elements the last call computed (all of them when it was a full pass).
  std::size_t recomputed() const { return recomputed_; }
  void clear() { valid_ = false; }

private:
  static constexpr std::uint32_t kUnknown = 0xffffffffu;
  // When more than this fraction of the vertices moved, a plain pass is
  // cheaper than the comparison.
  static constexpr double kFullPassFraction = 0.25;
  // How many vertices ahead the gather asks for their corner values.
  static constexpr std::size_t kGatherPrefetch = 4;

  double fullPass(const Soup& soup, std::span<const Vec> pos, std::vector<Vec>& grad,
                  const std::atomic<bool>* cancel);
  double finish(const Soup& soup, std::vector<Vec>& grad, const std::atomic<bool>* cancel, bool all);

  bool valid_ = false;
  std::uint32_t call_ = 0;     // stamp of the current call
  std::vector<Vec> pos_;       // the positions of the last call
  std::vector<char> moved_;    // per vertex, this call: its position differs from pos_
  std::vector<char> affected_; // per vertex, this call: in an element computed again
  // Per key: the tuple its values hold, the call that last confirmed them
  // (an element absent from a call's soup is not confirmed, so a key that
  // comes back later is computed again), its energy and corner gradients.
  std::vector<Element> tuple_;
  std::vector<std::uint32_t> stamp_;
  std::vector<double> energy_;
  std::vector<Vec> corner_;
  std::vector<char> staleFlag_;      // per soup index, this call: to compute again
  std::vector<std::uint32_t> stale_; // soup indices to compute in this call
  std::vector<double> ordered_;      // energies in element order, for the sum
  // The last result and the element count it was for: an unchanged soup
  // (the same keys with the same tuples, in the same order) at unchanged
  // positions has the same incidence and the same result.
  double energy0_ = 0.0;
  std::vector<Vec> grad0_;
  std::vector<std::uint32_t> degree0_; // each vertex's element count in that soup
  std::size_t count0_ = 0;
  std::uint64_t stamp0_ = 0; // that soup's connectivityStamp
  std::size_t recomputed_ = 0;
};

} // namespace vdt
