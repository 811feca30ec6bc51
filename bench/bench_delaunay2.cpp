// 2D Delaunay construction time: vdt's incremental builder against CGAL's
// Delaunay_triangulation_2 (range insert, spatially sorted) on the same
// uniform random points, in the same run. Prints figures; asserts nothing.
// Usage: bench_delaunay2 [N ...]   (default 100000 1000000)
#include "core/tri/delaunay2.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

template <class F> double bestOf(int runs, F&& f) {
  double best = 1e300;
  for (int r = 0; r < runs; ++r) {
    const auto t = Clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t).count());
  }
  return best;
}

} // namespace

int main(int argc, char** argv) {
  std::vector<std::size_t> sizes;
  for (int i = 1; i < argc; ++i)
    sizes.push_back(std::strtoull(argv[i], nullptr, 10));
  if (sizes.empty())
    sizes = {100000, 1000000};
  std::printf("%10s %12s %12s %8s %10s\n", "points", "vdt [s]", "CGAL [s]", "ratio", "triangles");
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

    const int runs = n <= 200000 ? 3 : 1;
    std::size_t ours = 0, theirs = 0;
    const double tv = bestOf(runs, [&] { ours = vdt::delaunay2(pts).mesh.n_faces(); });
    const double tc = bestOf(runs, [&] {
      CGAL::Delaunay_triangulation_2<K> dt(cgalPts.begin(), cgalPts.end());
      theirs = dt.number_of_faces();
    });
    std::printf("%10zu %12.3f %12.3f %8.2f %10zu%s\n", n, tv, tc, tv / tc, ours,
                ours == theirs ? "" : "  (triangle counts differ!)");
  }
  return 0;
}
