#include "optim/energy/mesh_energy2.h"

#include "optim/energy/mesh_energy_driver.h"

namespace vdt {

template struct MeshEnergy<TriangleKernel>;

} // namespace vdt
