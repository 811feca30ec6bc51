#include "optim/energy/mesh_energy3.h"

#include "optim/energy/energy_cache_impl.h"
#include "optim/energy/mesh_energy_driver.h"

namespace vdt {

template struct MeshEnergy<TetKernel>;
template class EnergyGradientCache<TetKernel>;

StarEnergy3 vertexStarEnergy3(const TetSoup& soup, std::span<const glm::dvec3> pos, std::uint32_t v) {
  StarEnergy3 s;
  for (std::uint32_t i = soup.incStart[v]; i < soup.incStart[v + 1]; ++i) {
    const std::uint32_t corner = soup.incCorner[i];
    const TetEnergyGradient eg = TetKernel::energyGradient(pos, soup.tets[corner / 4]);
    s.energy += eg.energy;
    s.grad += eg.grad[corner % 4];
  }
  return s;
}

} // namespace vdt
