// 2D Delaunay construction time: vdt's incremental builder against CGAL's
// Delaunay_triangulation_2 (range insert, spatially sorted) on the same
// uniform random points, in the same run: medians of alternating runs
// (alternating_runs.h). Prints figures; asserts nothing.
// Usage: bench_delaunay2 [--runs K] [N ...]   (default 100000 1000000; K 5)
#include "core/tri/delaunay2.h"

#include "alternating_runs.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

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
  std::printf("%10s %12s %12s %8s %10s   (medians of %d alternating runs)\n", "points", "vdt [s]", "CGAL [s]",
              "ratio", "triangles", runs);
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
    const vdt_bench::Alternating t = vdt_bench::alternate(
        runs, [&] { ours = vdt::delaunay2(pts).mesh.n_faces(); },
        [&] {
          CGAL::Delaunay_triangulation_2<K> dt(cgalPts.begin(), cgalPts.end());
          theirs = dt.number_of_faces();
        });
    std::printf("%10zu %12.3f %12.3f %8.2f %10zu%s\n", n, t.a, t.b, t.ratio, ours,
                ours == theirs ? "" : "  (triangle counts differ!)");
  }
  return 0;
}
