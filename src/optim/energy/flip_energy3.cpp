#include "optim/energy/flip_energy3.h"

#include "core/tet/flip_region3.h"
#include "optim/energy/tet_energy.h"

namespace vdt {

double flipEnergyGain(const TetComplex& mesh, const FaceFlip& flip, std::span<const TetId> created) {
  auto energyOf = [&](const std::array<VertexId, 4>& t) {
    return tetEnergy(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]), mesh.point(t[3]));
  };
  std::array<std::array<VertexId, 4>, 4> replaced;
  const std::size_t n = tetsReplacedByFlip(mesh, flip, created, replaced);
  double made = 0.0, gone = 0.0;
  for (TetId c : created)
    made += energyOf(mesh.tetVertices(c));
  for (std::size_t k = 0; k < n; ++k)
    gone += energyOf(replaced[k]);
  return made - gone;
}

FlipMark3 flipMark3(const TetComplex& mesh, const FaceFlip& flip, std::span<const TetId> created) {
  FlipMark3 mark = flipMarkEdge(flip);
  mark.gain = static_cast<float>(flipEnergyGain(mesh, flip, created));
  return mark;
}

} // namespace vdt
