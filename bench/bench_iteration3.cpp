// Fast-scheme iterations of the 3D optimiser at 10^5 vertices (cube scene),
// with their breakdown: energy + gradient, move (direction, line search,
// inversion checks), repair (Lawson flips, and the rebuild fallback when they
// get stuck). Prints figures only.
// Usage: bench_iteration3 [N] [iterations] [threads]
#include "core/points/scenes.h"
#include "core/tet/delaunay3.h"
#include "optim/energy/mesh_energy3.h"
#include "optim/energy/tet_soup.h"
#include "optim/scheme/optimizer3.h"

#include "iteration_against_pass.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 100000;
  const int iters = argc > 2 ? std::atoi(argv[2]) : 5;
  vdt::Optimizer3Options o;
  o.threads = argc > 3 ? std::atoi(argv[3]) : 0;
  const auto pts = vdt::makeScene({"cube", n, 1});
  const auto t0 = std::chrono::steady_clock::now();
  vdt::TetComplex mesh = vdt::delaunay3(pts).mesh;
  const double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  vdt::Optimizer3 opt(std::move(mesh), o);
  std::printf("cube, %zu vertices (%zu interior), %zu tets, Delaunay %.3f s, threads %d\n", n,
              opt.interiorVertexCount(), opt.mesh().finiteTetCount(), build, o.threads);
  std::printf("%5s %10s %10s %10s %10s %8s %7s %7s\n", "iter", "total[ms]", "energy", "move", "repair",
              "flips", "trials", "stuck");
  double sum = 0, sumE = 0, sumM = 0, sumR = 0;
  std::vector<double> seconds;
  vdt_bench::AlternatingPass pass(o.threads);
  vdt::EnergyWorkspace3 ws;
  std::vector<glm::dvec3> grad;
  for (int k = 0; k < iters; ++k) {
    const vdt::IterationRecord3 r = opt.iterate();
    const vdt::TetSoup soup = vdt::TetSoup::fromComplex(opt.mesh());
    pass.measure([&] { vdt::MeshEnergy3::energyGradient(soup, opt.mesh().points(), ws, grad); });
    std::printf("%5d %10.2f %10.2f %10.2f %10.2f %8zu %7d %7zu\n", r.iteration, 1e3 * r.seconds,
                1e3 * r.secondsEnergy, 1e3 * r.secondsMove, 1e3 * r.secondsRepair, r.flips,
                r.lineSearchTrials, r.stuckRepairs);
    sum += r.seconds;
    seconds.push_back(r.seconds);
    sumE += r.secondsEnergy;
    sumM += r.secondsMove;
    sumR += r.secondsRepair;
  }
  std::printf("mean  %10.2f %10.2f %10.2f %10.2f\n", 1e3 * sum / iters, 1e3 * sumE / iters,
              1e3 * sumM / iters, 1e3 * sumR / iters);
  pass.print(seconds);
  return 0;
}
