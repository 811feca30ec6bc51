#include "optim/energy/mesh_energy3.h"

#include "core/exact/predicates.h"
#include "optim/energy/mesh_energy2.h" // compensatedSum
#include "optim/energy/parallel_blocks.h"
#include "optim/energy/tet_energy.h"

namespace vdt {

namespace {
// A tet gradient costs about a microsecond: blocks of this many tets keep
// the scheduling overhead negligible and still balance well.
constexpr std::size_t kTetGrain = 1024;
constexpr std::size_t kVertexGrain = 4096;
} // namespace

double meshEnergy3(const TetSoup& soup, std::span<const glm::dvec3> pos, EnergyWorkspace3& ws) {
  ws.tetEnergy.resize(soup.tets.size());
  forEachInBlocks(soup.tets.size(), kTetGrain, ws.cancel, [&](std::size_t t) {
    const auto& v = soup.tets[t];
    ws.tetEnergy[t] = tetEnergy(pos[v[0]], pos[v[1]], pos[v[2]], pos[v[3]]);
  });
  return compensatedSum(ws.tetEnergy);
}

double meshEnergyGradient3(const TetSoup& soup, std::span<const glm::dvec3> pos, EnergyWorkspace3& ws,
                           std::vector<glm::dvec3>& grad) {
  ws.tetEnergy.resize(soup.tets.size());
  ws.cornerGrad.resize(4 * soup.tets.size());
  forEachInBlocks(soup.tets.size(), kTetGrain, ws.cancel, [&](std::size_t t) {
    const auto& v = soup.tets[t];
    const TetEnergyGradient eg = tetEnergyGradient(pos[v[0]], pos[v[1]], pos[v[2]], pos[v[3]]);
    ws.tetEnergy[t] = eg.energy;
    for (std::size_t k = 0; k < 4; ++k)
      ws.cornerGrad[4 * t + k] = eg.grad[k];
  });
  gatherCornerGradients(soup, ws.cornerGrad, kVertexGrain, ws.cancel, grad);
  return compensatedSum(ws.tetEnergy);
}

StarEnergy3 vertexStarEnergy3(const TetSoup& soup, std::span<const glm::dvec3> pos, std::uint32_t v) {
  StarEnergy3 s;
  for (std::uint32_t i = soup.incStart[v]; i < soup.incStart[v + 1]; ++i) {
    const std::uint32_t corner = soup.incCorner[i];
    const auto& t = soup.tets[corner / 4];
    const TetEnergyGradient eg = tetEnergyGradient(pos[t[0]], pos[t[1]], pos[t[2]], pos[t[3]]);
    s.energy += eg.energy;
    s.grad += eg.grad[corner % 4];
  }
  return s;
}

bool allTetsPositive(const TetSoup& soup, std::span<const glm::dvec3> pos, const std::atomic<bool>* cancel) {
  return allInBlocks(soup.tets.size(), kTetGrain, cancel, [&](std::size_t t) {
    const auto& v = soup.tets[t];
    return predicates::orient3d(pos[v[0]], pos[v[1]], pos[v[2]], pos[v[3]]) > 0;
  });
}

} // namespace vdt
