// 3D Delaunay construction time on the same uniform random points in the
// unit cube, in the same run: vdt's incremental (Bowyer–Watson, BRIO +
// Hilbert) and QuickHull (the thesis' lifted hull) constructions, CGAL's
// Delaunay_triangulation_3 (Epick, range insert: spatially sorted), and
// qhull's qdelaunay (a separate process reading a text file: its time
// includes parsing the input, and it is timed with `TI FILE s Qt`, the
// summary output only). The incremental construction and CGAL's run K times
// alternately: their medians and the median of the pairs' ratios
// (alternating_runs.h); the others once. Prints figures; asserts nothing.
// Usage: bench_delaunay3 [--no-quickhull] [--no-qdelaunay] [--runs K] [N ...]
//        (default 100000 1000000; K 3)
#include "core/tet/delaunay3.h"

#include "alternating_runs.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

double seconds(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Wall time of `qdelaunay` on the points, or a negative value when it is not installed.
double timeQhull(const std::vector<glm::dvec3>& pts) {
  const std::string path = "/tmp/vdt_bench_qhull_" + std::to_string(getpid()) + ".txt";
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f)
    return -1.0;
  std::fprintf(f, "3\n%zu\n", pts.size());
  for (const auto& p : pts)
    std::fprintf(f, "%.17g %.17g %.17g\n", p.x, p.y, p.z);
  std::fclose(f);
  const std::string cmd = "qdelaunay TI " + path + " s Qt > /dev/null 2>&1";
  const auto t = Clock::now();
  const int rc = std::system(cmd.c_str());
  const double s = seconds(t);
  std::remove(path.c_str());
  return rc == 0 ? s : -1.0;
}

} // namespace

int main(int argc, char** argv) {
  std::vector<std::size_t> sizes;
  bool quickhull = true, qdelaunay = true;
  int runs = 3;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--no-quickhull") == 0)
      quickhull = false;
    else if (std::strcmp(argv[i], "--no-qdelaunay") == 0)
      qdelaunay = false;
    else if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc)
      runs = std::atoi(argv[++i]);
    else
      sizes.push_back(std::strtoull(argv[i], nullptr, 10));
  }
  if (sizes.empty())
    sizes = {100000, 1000000};
  std::printf(
      "%9s %10s %10s %10s %10s %11s %9s %8s (seconds; incr and CGAL: medians of %d alternating runs)\n",
      "points", "vdt incr", "vdt qhull", "CGAL", "qdelaunay", "incr/CGAL", "tets", "B/tet", runs);
  for (std::size_t n : sizes) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<glm::dvec3> pts(n);
    for (auto& p : pts)
      p = {u(rng), u(rng), u(rng)};

    std::vector<K::Point_3> cgalPts;
    cgalPts.reserve(n);
    for (const auto& p : pts)
      cgalPts.emplace_back(p.x, p.y, p.z);
    std::size_t tets = 0, cgalTets = 0;
    double bytesPerTet = 0;
    const vdt_bench::Alternating alt = vdt_bench::alternate(
        runs,
        [&] {
          const vdt::Delaunay3Result inc = vdt::delaunay3(pts, vdt::Delaunay3Method::Incremental);
          tets = inc.mesh.finiteTetCount();
          bytesPerTet = inc.mesh.bytesPerTet();
        },
        [&] {
          CGAL::Delaunay_triangulation_3<K> dt(cgalPts.begin(), cgalPts.end());
          cgalTets = dt.number_of_finite_cells();
        });

    double tQh = -1.0;
    std::size_t qhTets = tets;
    if (quickhull) {
      const auto t = Clock::now();
      const vdt::Delaunay3Result qh = vdt::delaunay3(pts, vdt::Delaunay3Method::QuickHull);
      tQh = seconds(t);
      qhTets = qh.mesh.finiteTetCount();
    }
    const double tQhull = qdelaunay ? timeQhull(pts) : -1.0;

    auto cell = [](double s) { return s < 0 ? std::string("-") : std::to_string(s).substr(0, 6); };
    std::printf("%9zu %10s %10s %10s %10s %11.2f %9zu %8.1f%s\n", n, cell(alt.a).c_str(), cell(tQh).c_str(),
                cell(alt.b).c_str(), cell(tQhull).c_str(), alt.ratio, tets, bytesPerTet,
                (tets == cgalTets && tets == qhTets) ? "" : "  (tet counts differ!)");
  }
  return 0;
}
