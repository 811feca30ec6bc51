// One fast-scheme iteration of the 2D optimiser at 10^5 vertices (disk
// scene), with its breakdown: energy + gradient, move (direction, line
// search, inversion checks), repair (Lawson flips). Prints figures only.
// Usage: bench_iteration2 [N] [iterations] [threads]
#include "core/points/scenes.h"
#include "core/tri/delaunay2.h"
#include "optim/energy/mesh_energy2.h"
#include "optim/energy/triangle_soup.h"
#include "optim/scheme/optimizer2.h"

#include "iteration_against_pass.h"

#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 100000;
  const int iters = argc > 2 ? std::atoi(argv[2]) : 10;
  vdt::Optimizer2Options o;
  o.threads = argc > 3 ? std::atoi(argv[3]) : 0;
  std::vector<glm::dvec2> pts;
  for (const auto& p : vdt::makeScene({"disk", n, 1}))
    pts.push_back({p.x, p.y});
  vdt::Optimizer2 opt(vdt::delaunay2(pts).mesh, o);
  std::printf("disk, %zu vertices, %zu triangles, threads %d\n", n, opt.mesh().n_faces(), o.threads);
  std::printf("%5s %10s %10s %10s %10s %8s %7s\n", "iter", "total[ms]", "energy", "move", "repair", "flips",
              "trials");
  double sum = 0, sumE = 0, sumM = 0, sumR = 0;
  std::vector<double> seconds;
  vdt_bench::AlternatingPass pass(o.threads);
  vdt::EnergyWorkspace2 ws;
  std::vector<glm::dvec2> grad;
  for (int k = 0; k < iters; ++k) {
    const vdt::IterationRecord2 r = opt.iterate();
    const vdt::TriangleSoup soup = vdt::TriangleSoup::fromMesh(opt.mesh());
    pass.measure([&] { vdt::MeshEnergy2::energyGradient(soup, soup.pos, ws, grad); });
    std::printf("%5d %10.2f %10.2f %10.2f %10.2f %8zu %7d\n", r.iteration, 1e3 * r.seconds,
                1e3 * r.secondsEnergy, 1e3 * r.secondsMove, 1e3 * r.secondsRepair, r.flips,
                r.lineSearchTrials);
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
