// Peak memory of the Delaunay construction, vdt against CGAL, on the same
// uniform random points (issue 14: "bytes per tet and peak RSS at 10^6
// points against CGAL's"). Each construction runs in a child process of its
// own, so that each peak resident set (getrusage of the child) is that
// construction's alone: one child makes only the points (the baseline), one
// makes them and vdt's Delaunay complex, one makes them and CGAL's
// triangulation (Epick, range insert, sequential; for 2D
// Delaunay_triangulation_2 against vdt's OpenMesh mesh). Prints figures;
// asserts nothing.
// Usage: bench_memory [--dim 2|3] [N ...]   (default 3D, 1000000)
#include "core/tet/delaunay3.h"
#include "core/tri/delaunay2.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

template <class P> std::vector<P> randomPoints(std::size_t n, int dim) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<P> pts(n);
  for (auto& p : pts)
    for (int k = 0; k < dim; ++k)
      p[k] = u(rng);
  return pts;
}

// What a child does; returns the element count it built (written back
// through the exit status would lose it, so it prints it).
enum class Build { PointsOnly, Vdt, Cgal };

std::size_t build(Build what, std::size_t n, int dim) {
  if (dim == 3) {
    const auto pts = randomPoints<glm::dvec3>(n, 3);
    if (what == Build::Vdt)
      return vdt::delaunay3(pts).mesh.finiteTetCount();
    if (what == Build::Cgal) {
      std::vector<K::Point_3> cp;
      cp.reserve(n);
      for (const auto& p : pts)
        cp.emplace_back(p.x, p.y, p.z);
      const CGAL::Delaunay_triangulation_3<K> dt(cp.begin(), cp.end());
      return dt.number_of_finite_cells();
    }
    return 0;
  }
  const auto pts = randomPoints<glm::dvec2>(n, 2);
  if (what == Build::Vdt)
    return vdt::delaunay2(pts).mesh.n_faces();
  if (what == Build::Cgal) {
    std::vector<K::Point_2> cp;
    cp.reserve(n);
    for (const auto& p : pts)
      cp.emplace_back(p.x, p.y);
    const CGAL::Delaunay_triangulation_2<K> dt(cp.begin(), cp.end());
    return dt.number_of_faces();
  }
  return 0;
}

struct Peak {
  double mb = -1.0;         // peak resident set of the child
  std::size_t elements = 0; // what it built
};

Peak measure(Build what, std::size_t n, int dim) {
  int fds[2];
  if (pipe(fds) != 0)
    return {};
  const pid_t pid = fork();
  if (pid < 0)
    return {};
  if (pid == 0) {
    close(fds[0]);
    const std::size_t count = build(what, n, dim);
    const bool ok = write(fds[1], &count, sizeof count) == static_cast<ssize_t>(sizeof count);
    _exit(ok ? 0 : 1);
  }
  close(fds[1]);
  Peak p;
  if (read(fds[0], &p.elements, sizeof p.elements) != static_cast<ssize_t>(sizeof p.elements))
    p.elements = 0;
  close(fds[0]);
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0)
    p.mb = static_cast<double>(usage.ru_maxrss) / 1024.0; // kilobytes on Linux
  return p;
}

} // namespace

int main(int argc, char** argv) {
  int dim = 3;
  std::vector<std::size_t> sizes;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--dim") == 0 && i + 1 < argc)
      dim = std::atoi(argv[++i]) == 2 ? 2 : 3;
    else
      sizes.push_back(std::strtoull(argv[i], nullptr, 10));
  }
  if (sizes.empty())
    sizes = {1000000};
  const char* element = dim == 3 ? "tet" : "triangle";
  std::printf("%dD Delaunay, peak resident set of a child process per construction (MB); the points alone "
              "are the baseline\n",
              dim);
  std::printf("%9s %10s %10s %10s %12s %12s %10s\n", "points", "points", "vdt", "CGAL", "vdt B/elem",
              "CGAL B/elem", "vdt/CGAL");
  for (std::size_t n : sizes) {
    const Peak base = measure(Build::PointsOnly, n, dim);
    const Peak v = measure(Build::Vdt, n, dim);
    const Peak c = measure(Build::Cgal, n, dim);
    auto perElement = [&](const Peak& p) {
      return p.elements ? (p.mb - base.mb) * 1024.0 * 1024.0 / static_cast<double>(p.elements) : 0.0;
    };
    std::printf("%9zu %10.1f %10.1f %10.1f %12.1f %12.1f %10.2f   (%zu and %zu %ss)\n", n, base.mb, v.mb,
                c.mb, perElement(v), perElement(c), (v.mb - base.mb) / (c.mb - base.mb), v.elements,
                c.elements, element);
  }
  return 0;
}
