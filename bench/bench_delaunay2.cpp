// 2D Delaunay construction time: vdt's incremental builder against CGAL's
// Delaunay_triangulation_2 (range insert, spatially sorted) on the same
// uniform random points, in the same run: medians of alternating runs
// (alternating_runs.h). Prints figures; asserts nothing.
// Usage: bench_delaunay2 [--runs K] [N ...]   (default 100000 1000000; K 5)
#include "core/tri/delaunay2.h"

#include "alternating_runs.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

int main(int argc, char** argv) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<std::size_t> sizes;
  int runs = 5;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc)
      runs = std::atoi(argv[++i]);
    else
      sizes.push_back(std::strtoull(argv[i], nullptr, 10));
  }
  if (sizes.empty())
    sizes = {100000, 1000000};
  // "flat/CGAL": the ratio without the OpenMesh fill (vdt's construction on
  // its flat arrays alone); "fill": the fill's share of vdt's time.
  std::printf("%10s %12s %12s %8s %10s %11s %11s   (medians of %d alternating runs)\n", "points", "vdt [s]",
              "CGAL [s]", "ratio", "triangles", "flat/CGAL", "fill", runs);
  for (std::size_t n : sizes) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<glm::dvec2> pts(n);
    for (auto& p : pts)
      p = {u(rng), u(rng)};
    std::vector<K::Point_2> cgalPts;
    cgalPts.reserve(n);
    for (const auto& p : pts)
      cgalPts.emplace_back(p.x, p.y);

    std::size_t ours = 0, theirs = 0;
    std::vector<double> fill; // the share of vdt's time spent filling OpenMesh
    const vdt_bench::Alternating t = vdt_bench::alternate(
        runs,
        [&] {
          const vdt::Delaunay2Result r = vdt::delaunay2(pts);
          ours = r.mesh.n_faces();
          fill.push_back(r.stats.secondsFill / (r.stats.secondsBuild + r.stats.secondsFill));
        },
        [&] {
          CGAL::Delaunay_triangulation_2<K> dt(cgalPts.begin(), cgalPts.end());
          theirs = dt.number_of_faces();
        });
    std::sort(fill.begin(), fill.end());
    const double fillShare = fill[fill.size() / 2];
    std::printf("%10zu %12.3f %12.3f %8.2f %10zu %11.2f %10.0f%%%s\n", n, t.a, t.b, t.ratio, ours,
                t.ratio * (1.0 - fillShare), 100.0 * fillShare,
                ours == theirs ? "" : "  (triangle counts differ!)");
  }
  return 0;
}
