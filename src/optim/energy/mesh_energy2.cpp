#include "optim/energy/mesh_energy2.h"

#include "optim/energy/energy_cache_impl.h"
#include "optim/energy/mesh_energy_driver.h"

namespace vdt {

template struct MeshEnergy<TriangleKernel>;
template class EnergyGradientCache<TriangleKernel>;

} // namespace vdt
