#include "mesh_energy2d.h"

#include "core/predicates.h"
#include "triangle_energy.h"

#include <atomic>
#include <cmath>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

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

double meshEnergy(const TriangleSoup2& soup, std::span<const glm::dvec2> pos, EnergyWorkspace2& ws) {
  ws.faceEnergy.resize(soup.tris.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, soup.tris.size(), kGrain), [&](const auto& r) {
    if (ws.cancelled())
      return;
    for (std::size_t t = r.begin(); t != r.end(); ++t) {
      const auto& tri = soup.tris[t];
      ws.faceEnergy[t] = triangleEnergy(pos[tri[0]], pos[tri[1]], pos[tri[2]]);
    }
  });
  return compensatedSum(ws.faceEnergy);
}

double meshEnergyGradient(const TriangleSoup2& soup, std::span<const glm::dvec2> pos, EnergyWorkspace2& ws,
                          std::vector<glm::dvec2>& grad) {
  ws.faceEnergy.resize(soup.tris.size());
  ws.cornerGrad.resize(3 * soup.tris.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, soup.tris.size(), kGrain), [&](const auto& r) {
    if (ws.cancelled())
      return;
    for (std::size_t t = r.begin(); t != r.end(); ++t) {
      const auto& tri = soup.tris[t];
      const TriangleEnergyGradient eg = triangleEnergyGradient(pos[tri[0]], pos[tri[1]], pos[tri[2]]);
      ws.faceEnergy[t] = eg.energy;
      for (std::size_t k = 0; k < 3; ++k)
        ws.cornerGrad[3 * t + k] = eg.grad[k];
    }
  });
  // Gather per vertex in incidence order: deterministic, no atomics.
  grad.resize(soup.numVertices());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, soup.numVertices(), kGrain), [&](const auto& r) {
    for (std::size_t v = r.begin(); v != r.end(); ++v) {
      glm::dvec2 g(0.0);
      for (std::uint32_t i = soup.incStart[v]; i < soup.incStart[v + 1]; ++i)
        g += ws.cornerGrad[soup.incCorner[i]];
      grad[v] = g;
    }
  });
  return compensatedSum(ws.faceEnergy);
}

bool allTrianglesPositive(const TriangleSoup2& soup, std::span<const glm::dvec2> pos,
                          const std::atomic<bool>* cancel) {
  std::atomic<bool> ok{true};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, soup.tris.size(), kGrain), [&](const auto& r) {
    if (cancel && cancel->load(std::memory_order_relaxed))
      ok.store(false, std::memory_order_relaxed);
    for (std::size_t t = r.begin(); t != r.end() && ok.load(std::memory_order_relaxed); ++t) {
      const auto& tri = soup.tris[t];
      if (predicates::orient2d(pos[tri[0]], pos[tri[1]], pos[tri[2]]) <= 0)
        ok.store(false, std::memory_order_relaxed);
    }
  });
  return ok.load();
}

} // namespace vdt
