// Cost growth (issue 14): the time of the Delaunay construction and of one
// fast iteration against the number of points, 2D (disk) and 3D (cube),
// from 10^4 to 10^6, with the exponent of a least-squares fit of
// log(time) against log(N). Writes the figures with vdt's own plotting
// (figure_plots.h): growth.png (log-log), growth.svg and growth.csv in the
// folder given. Each time is the median of three: a construction's (the
// first in the process also starts TBB's threads, and one run on this
// shared machine can be off by half at 10^4), and one iteration's (the
// first has the energy cache still empty). Prints figures; asserts nothing.
// Usage: bench_growth [OUT_DIR] [N ...]   (default bench/results, 10^4 3·10^4 10^5 3·10^5 10^6)
#include "core/base/atomic_file.h"
#include "core/points/scenes.h"
#include "core/tet/delaunay3.h"
#include "core/tri/delaunay2.h"
#include "optim/scheme/optimizer2.h"
#include "optim/scheme/optimizer3.h"
#include "render/draw/figure_raster.h"
#include "render/view/svg_figure.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

double median3(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Slope of the least-squares line through (log N, log t).
double exponent(const std::vector<double>& n, const std::vector<double>& t) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double k = double(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double x = std::log(n[i]), y = std::log(t[i]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (k * sxy - sx * sy) / (k * sxx - sx * sx);
}

struct Row {
  double n, build2, iter2, build3, iter3;
};

Row measure(std::size_t n) {
  Row r{double(n), 0, 0, 0, 0};
  {
    std::vector<glm::dvec2> pts;
    for (const auto& p : vdt::makeScene({"disk", n, 1}))
      pts.push_back({p.x, p.y});
    std::vector<double> build;
    for (int k = 0; k < 3; ++k) { // each into fresh memory, as a program's one construction
      const auto t = Clock::now();
      const vdt::Delaunay2Result built = vdt::delaunay2(pts);
      build.push_back(since(t));
    }
    r.build2 = median3(build);
    vdt::Mesh2 mesh;
    vdt::delaunay2Into(pts, mesh);
    vdt::Optimizer2 opt(std::move(mesh), vdt::Optimizer2Options{});
    std::vector<double> it;
    for (int k = 0; k < 3; ++k)
      it.push_back(opt.iterate().seconds);
    r.iter2 = median3(it);
  }
  {
    const auto pts = vdt::makeScene({"cube", n, 1});
    std::vector<double> build;
    vdt::TetComplex mesh;
    for (int k = 0; k < 3; ++k) {
      const auto t = Clock::now();
      vdt::Delaunay3Result built = vdt::delaunay3(pts);
      build.push_back(since(t));
      mesh = std::move(built.mesh);
    }
    r.build3 = median3(build);
    vdt::Optimizer3 opt(std::move(mesh), vdt::Optimizer3Options{});
    std::vector<double> it;
    for (int k = 0; k < 3; ++k)
      it.push_back(opt.iterate().seconds);
    r.iter3 = median3(it);
  }
  return r;
}

} // namespace

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "bench/results";
  std::vector<std::size_t> sizes;
  for (int i = 2; i < argc; ++i)
    sizes.push_back(std::strtoull(argv[i], nullptr, 10));
  if (sizes.empty())
    sizes = {10000, 30000, 100000, 300000, 1000000};
  std::printf("%9s %12s %12s %12s %12s   (seconds, medians of 3)\n", "points", "2D Delaunay", "2D iteration",
              "3D Delaunay", "3D iteration");
  std::vector<Row> rows;
  for (std::size_t n : sizes) {
    rows.push_back(measure(n));
    const Row& r = rows.back();
    std::printf("%9zu %12.4f %12.4f %12.4f %12.4f\n", n, r.build2, r.iter2, r.build3, r.iter3);
    std::fflush(stdout);
  }
  std::vector<double> n, b2, i2, b3, i3;
  for (const Row& r : rows) {
    n.push_back(r.n);
    b2.push_back(r.build2);
    i2.push_back(r.iter2);
    b3.push_back(r.build3);
    i3.push_back(r.iter3);
  }
  char name[4][64];
  std::snprintf(name[0], sizeof name[0], "2D Delaunay, N^%.2f", exponent(n, b2));
  std::snprintf(name[1], sizeof name[1], "2D iteration, N^%.2f", exponent(n, i2));
  std::snprintf(name[2], sizeof name[2], "3D Delaunay, N^%.2f", exponent(n, b3));
  std::snprintf(name[3], sizeof name[3], "3D iteration, N^%.2f", exponent(n, i3));
  std::printf("fitted exponents: %s; %s; %s; %s\n", name[0], name[1], name[2], name[3]);

  vdt::render::SvgPlot plot{"vdt: time against the number of points (2-core machine)",
                            "points N",
                            "seconds",
                            {{name[0], n, b2}, {name[1], n, i2}, {name[2], n, b3}, {name[3], n, i3}},
                            true,
                            true};
  std::string csv = "points,delaunay2_s,iteration2_s,delaunay3_s,iteration3_s\n";
  for (const Row& r : rows) {
    char line[160];
    std::snprintf(line, sizeof line, "%.0f,%.6f,%.6f,%.6f,%.6f\n", r.n, r.build2, r.iter2, r.build3, r.iter3);
    csv += line;
  }
  vdt::writeTextAtomically(out + "/growth.csv", csv);
  vdt::writeTextAtomically(out + "/growth.svg", vdt::render::svgLinePlot(plot));
  vdt::render::writePng(vdt::render::linePlotImage(plot), out + "/growth.png");
  std::printf("wrote %s/growth.png, growth.svg and growth.csv\n", out.c_str());
  return 0;
}
