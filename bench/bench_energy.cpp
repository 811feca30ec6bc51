// Cost per call of the energy kernels of the optimiser's inner loops: Λ, the triangle energy with its
// gradient, the tet energy with its gradient, over 10^6 random inputs each (angles uniform in (0, π),
// points uniform in the unit square or cube). One thread, independent calls (throughput), best of five
// passes. Prints ns per call; asserts nothing about time.
#include "optim/energy/lobachevsky.h"
#include "optim/energy/tet_energy.h"
#include "optim/energy/triangle_energy.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

namespace {

template <class F> double nsPerCall(std::size_t n, F&& body) {
  double best = 1e300;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < n; ++i)
      body(i);
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(n));
  }
  return best;
}

} // namespace

int main() {
  constexpr std::size_t n = 1000000;
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  std::vector<double> theta(n);
  for (auto& t : theta)
    t = std::numbers::pi * unit(rng); // triangle angles lie in (0, π)
  std::vector<glm::dvec2> tri(3 * n);
  for (auto& p : tri)
    p = {unit(rng), unit(rng)};
  std::vector<glm::dvec3> tet(4 * n);
  for (auto& p : tet)
    p = {unit(rng), unit(rng), unit(rng)};

  double sink = 0.0;
  const double lob = nsPerCall(n, [&](std::size_t i) { sink += vdt::lobachevsky(theta[i]); });
  const double triE = nsPerCall(
      n, [&](std::size_t i) { sink += vdt::triangleEnergy(tri[3 * i], tri[3 * i + 1], tri[3 * i + 2]); });
  const double triG = nsPerCall(n, [&](std::size_t i) {
    const auto g = vdt::triangleEnergyGradient(tri[3 * i], tri[3 * i + 1], tri[3 * i + 2]);
    sink += g.energy + g.grad[0].x + g.grad[1].y + g.grad[2].x;
  });
  const double tetE = nsPerCall(n, [&](std::size_t i) {
    sink += vdt::tetEnergy(tet[4 * i], tet[4 * i + 1], tet[4 * i + 2], tet[4 * i + 3]);
  });
  const double tetG = nsPerCall(n, [&](std::size_t i) {
    const auto g = vdt::tetEnergyGradient(tet[4 * i], tet[4 * i + 1], tet[4 * i + 2], tet[4 * i + 3]);
    sink += g.energy + g.grad[0].x + g.grad[1].y + g.grad[2].z + g.grad[3].x;
  });

  std::printf("lobachevsky              %7.1f ns/call\n", lob);
  std::printf("triangleEnergy           %7.1f ns/call\n", triE);
  std::printf("triangleEnergyGradient   %7.1f ns/call\n", triG);
  std::printf("tetEnergy                %7.1f ns/call\n", tetE);
  std::printf("tetEnergyGradient        %7.1f ns/call\n", tetG);
  std::printf("(checksum %.6g)\n", sink);
  return 0;
}
