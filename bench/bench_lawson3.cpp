// The 3D Lawson repair's throughput: a Delaunay complex of the cube scene
// whose interior vertices were each moved by a random step (a normal of
// 0.05 of the mean spacing per axis, a move kept only when no tet of its
// star inverts), repaired by lawsonRepair3 from the full scan, on a fresh
// copy each run. The flips are sequential and read tets and points at
// random, so this is the figure their memory order and prefetching change.
// Prints figures only.
// Usage: bench_lawson3 [N] [runs]   (default 100000, 7)
#include "core/exact/predicates.h"
#include "core/points/scenes.h"
#include "core/tet/delaunay3.h"
#include "core/tet/tet_flips.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 100000;
  const int runs = std::max(1, argc > 2 ? std::atoi(argv[2]) : 7);
  vdt::TetComplex mesh = vdt::delaunay3(vdt::makeScene({"cube", n, 1})).mesh;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> step(0.0, 0.05 * std::cbrt(1.0 / static_cast<double>(n)));
  std::vector<vdt::TetId> star;
  std::size_t moved = 0;
  for (vdt::VertexId v = 0; v < mesh.vertexCount(); ++v) {
    if (mesh.isOnHull(v))
      continue;
    const glm::dvec3 q = mesh.point(v) + glm::dvec3(step(rng), step(rng), step(rng));
    mesh.incidentTets(v, star);
    const bool positive = std::all_of(star.begin(), star.end(), [&](vdt::TetId t) {
      std::array<glm::dvec3, 4> x;
      for (int k = 0; k < 4; ++k) {
        const vdt::VertexId w = mesh.tetVertices(t)[k];
        x[k] = w == v ? q : mesh.point(w);
      }
      return !mesh.isGhost(t) && vdt::predicates::orient3d(x[0], x[1], x[2], x[3]) > 0;
    });
    if (positive) {
      mesh.setPoint(v, q);
      ++moved;
    }
  }
  std::vector<double> seconds;
  vdt::Repair3Stats stats;
  for (int r = 0; r < runs; ++r) {
    vdt::TetComplex copy = mesh;
    const auto t0 = std::chrono::steady_clock::now();
    stats = vdt::lawsonRepair3(copy);
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(seconds.begin(), seconds.end());
  const double median = seconds[seconds.size() / 2];
  const std::size_t flips = stats.flips23 + stats.flips32 + stats.flips44;
  std::printf("cube, %zu vertices (%zu moved), %zu tets: %zu flips (2-3 %zu, 3-2 %zu, 4-4 %zu), %s\n", n,
              moved, mesh.finiteTetCount(), flips, stats.flips23, stats.flips32, stats.flips44,
              stats.delaunay ? "Delaunay after" : "NOT Delaunay after");
  std::printf("repair %.1f ms (median of %d), %.0f ns per flip\n", 1e3 * median, runs,
              1e9 * median / static_cast<double>(std::max<std::size_t>(flips, 1)));
  return 0;
}
