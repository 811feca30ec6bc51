#include "optim/energy/mesh_energy2.h"

#include "core/exact/predicates.h"
#include "optim/energy/parallel_blocks.h"
#include "optim/energy/triangle_energy.h"

#include <atomic>
#include <cmath>

namespace vdt {

namespace {
constexpr std::size_t kGrain = 2048;
}

double compensatedSum(std::span<const double> values) {
  double sum = 0.0, c = 0.0;
  for (double x : values) {
    const double t = sum + x;
    c += std::abs(sum) >= std::abs(x) ? (sum - t) + x : (x - t) + sum;
    sum = t;
  }
  return sum + c;
}

double meshEnergy2(const TriangleSoup& soup, std::span<const glm::dvec2> pos, EnergyWorkspace2& ws) {
  ws.faceEnergy.resize(soup.tris.size());
  forEachInBlocks(soup.tris.size(), kGrain, ws.cancel, [&](std::size_t t) {
    const auto& tri = soup.tris[t];
    ws.faceEnergy[t] = triangleEnergy(pos[tri[0]], pos[tri[1]], pos[tri[2]]);
  });
  return compensatedSum(ws.faceEnergy);
}

double meshEnergyGradient2(const TriangleSoup& soup, std::span<const glm::dvec2> pos, EnergyWorkspace2& ws,
                           std::vector<glm::dvec2>& grad) {
  ws.faceEnergy.resize(soup.tris.size());
  ws.cornerGrad.resize(3 * soup.tris.size());
  forEachInBlocks(soup.tris.size(), kGrain, ws.cancel, [&](std::size_t t) {
    const auto& tri = soup.tris[t];
    const TriangleEnergyGradient eg = triangleEnergyGradient(pos[tri[0]], pos[tri[1]], pos[tri[2]]);
    ws.faceEnergy[t] = eg.energy;
    for (std::size_t k = 0; k < 3; ++k)
      ws.cornerGrad[3 * t + k] = eg.grad[k];
  });
  gatherCornerGradients(soup, ws.cornerGrad, kGrain, nullptr, grad);
  return compensatedSum(ws.faceEnergy);
}

bool allTrianglesPositive(const TriangleSoup& soup, std::span<const glm::dvec2> pos,
                          const std::atomic<bool>* cancel) {
  return allInBlocks(soup.tris.size(), kGrain, cancel, [&](std::size_t t) {
    const auto& tri = soup.tris[t];
    return predicates::orient2d(pos[tri[0]], pos[tri[1]], pos[tri[2]]) > 0;
  });
}

} // namespace vdt
