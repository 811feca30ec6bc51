#pragma once
// MeshEnergy's evaluation (mesh_energy.h), for the file that instantiates it
// for its dimension's kernel (mesh_energy2.cpp, mesh_energy3.cpp).
#include "optim/energy/mesh_energy.h"
#include "optim/energy/parallel_blocks.h"

#include <algorithm>
#include <cstddef>

namespace vdt {

template <class Kernel>
double MeshEnergy<Kernel>::energy(const Soup& soup, std::span<const Vec> pos, Workspace& ws) {
  const auto& elements = Kernel::elements(soup);
  ws.elementEnergy.resize(elements.size());
  forEachInBlocks(elements.size(), Kernel::kElementGrain, ws.cancel,
                  [&](std::size_t e) { ws.elementEnergy[e] = Kernel::energy(pos, elements[e]); });
  return compensatedSum(ws.elementEnergy);
}

template <class Kernel>
double MeshEnergy<Kernel>::energyGradient(const Soup& soup, std::span<const Vec> pos, Workspace& ws,
                                          std::vector<Vec>& grad) {
  constexpr std::size_t K = Kernel::kCorners;
  const auto& elements = Kernel::elements(soup);
  ws.elementEnergy.resize(elements.size());
  ws.cornerGrad.resize(K * elements.size());
  forEachInBlocks(elements.size(), Kernel::kElementGrain, ws.cancel, [&](std::size_t e) {
    const auto eg = Kernel::energyGradient(pos, elements[e]);
    ws.elementEnergy[e] = eg.energy;
    for (std::size_t k = 0; k < K; ++k)
      ws.cornerGrad[K * e + k] = eg.grad[k];
  });
  gatherCornerGradients(soup, ws.cornerGrad, Kernel::kVertexGrain, ws.cancel, grad);
  return compensatedSum(ws.elementEnergy);
}

template <class Kernel>
bool MeshEnergy<Kernel>::allPositive(const Soup& soup, std::span<const Vec> pos,
                                     const std::atomic<bool>* cancel) {
  const auto& elements = Kernel::elements(soup);
  return allInBlocks(elements.size(), Kernel::kElementGrain, cancel,
                     [&](std::size_t e) { return Kernel::positive(pos, elements[e]); });
}

template <class Kernel>
bool MeshEnergy<Kernel>::positiveAmong(const Soup& soup, std::span<const Vec> pos,
                                       std::span<const std::uint32_t> elements) {
  const auto& all = Kernel::elements(soup);
  return std::all_of(elements.begin(), elements.end(),
                     [&](std::uint32_t e) { return Kernel::positive(pos, all[e]); });
}

} // namespace vdt
