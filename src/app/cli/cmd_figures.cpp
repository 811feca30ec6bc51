// vdt figures: the figure set of a lecture or a paper from one scene, the
// thesis' Chapter 4 comparison: the scene optimised by each energy asked for
// (hyperbolic, ODT, CVT), then the energy and the smallest angle against
// iteration, the angle histograms before and after, and the meshes, each as
// PNG (slides) and SVG (vector, for papers; the 3D meshes as PNG only), with
// CSV for the numbers.
#include "app/cli/commands.h"
#include "app/cli/optimize_run.h"
#include "core/base/atomic_file.h"
#include "core/base/errors.h"
#include "core/tet/quality3.h"
#include "optim/energy/triangle_energy.h"
#include "optim/report/evaluate2.h"
#include "optim/report/evaluate3.h"
#include "optim/scheme/optimizer2.h"
#include "optim/scheme/optimizer3.h"
#include "render/draw/figure_raster.h"
#include "render/view/svg_figure.h"

#include <cstdio>
#include <iostream>
#include <sstream>

namespace vdt {
namespace {

// One energy's run: the hyperbolic energy (the yardstick all are compared
// by) and the smallest angle after each iteration, iteration 0 first.
struct EnergyRun {
  std::string energy;
  std::vector<double> iteration, hyperbolic, minAngle;
  std::vector<std::size_t> histogram; // 180 bins of 1°, after the run
  bool converged = false;
};

template <int Dim> struct FigureDim;

template <> struct FigureDim<2> {
  using Optimizer = Optimizer2;
  using Options = Optimizer2Options;
  static constexpr const char* angle = "interior angle";
  static auto quality(const Mesh2& m) {
    const Quality2 q = evaluate2(m);
    return std::make_pair(q.angleMinDeg, q.angleHistogram);
  }
  static void picture(const Mesh2& m, int iteration, double energy, const PictureOptions& p,
                      const std::string& path) {
    writeMeshPicture2(m, iteration, energy, p, path);
  }
};

template <> struct FigureDim<3> {
  using Optimizer = Optimizer3;
  using Options = Optimizer3Options;
  static constexpr const char* angle = "dihedral angle";
  // Without evaluate3's exact Delaunay test, which costs most of a
  // 10^5-tet run's figures.
  static auto quality(const TetComplex& m) {
    DihedralSummary d = dihedralSummary(tetQualities(m.points(), m.finiteTets()));
    return std::make_pair(d.minDeg, std::move(d.histogram));
  }
  static void picture(const TetComplex& m, int, double, PictureOptions p, const std::string& path) {
    p.colorBy = "min-dihedral";
    writeMeshPicture3(m.toTetMesh(), p, path);
  }
};

std::string csvOfRuns(const std::vector<EnergyRun>& runs, bool angles) {
  std::ostringstream out;
  out.precision(12);
  out << "energy,iteration," << (angles ? "min_angle_deg" : "hyperbolic_energy") << "\n";
  for (const auto& r : runs)
    for (std::size_t i = 0; i < r.iteration.size(); ++i)
      out << r.energy << "," << r.iteration[i] << "," << (angles ? r.minAngle[i] : r.hyperbolic[i]) << "\n";
  return out.str();
}

std::string csvOfHistograms(const std::vector<std::size_t>& initial, const std::vector<EnergyRun>& runs) {
  std::ostringstream out;
  out << "bin_lo_deg,bin_hi_deg,initial";
  for (const auto& r : runs)
    out << "," << r.energy;
  out << "\n";
  for (std::size_t b = 0; b < initial.size(); ++b) {
    out << b << "," << b + 1 << "," << initial[b];
    for (const auto& r : runs)
      out << "," << (b < r.histogram.size() ? r.histogram[b] : 0);
    out << "\n";
  }
  return out.str();
}

// Bins merged `factor` at a time: 1° bins make a noisy figure.
std::vector<double> merged(const std::vector<std::size_t>& bins, std::size_t factor) {
  std::vector<double> out((bins.size() + factor - 1) / factor, 0.0);
  for (std::size_t b = 0; b < bins.size(); ++b)
    out[b / factor] += double(bins[b]);
  return out;
}

render::SvgMesh svgOf(const Mesh2& mesh, const std::string& title) {
  render::SvgMesh m;
  m.title = title;
  m.barLabel = "energy ratio";
  m.lo = 0.8f;
  m.hi = 1.0f;
  for (auto v : mesh.vertices())
    m.positions.push_back(pos2(mesh, v));
  for (auto f : mesh.faces()) {
    std::array<std::uint32_t, 3> t{};
    int k = 0;
    for (auto v : mesh.fv_range(f))
      t[std::size_t(k++)] = std::uint32_t(v.idx());
    m.triangles.push_back(t);
    m.values.push_back(
        float(triangleEnergy(m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]) / kTriangleEnergyMax));
  }
  return m;
}

template <int Dim, class SceneMesh>
int figures(SceneMesh s, const FigureOptions& f, const std::string& outDir) {
  using D = FigureDim<Dim>;
  OutputFolder dir(outDir);
  auto text = [&](const std::string& name, const std::string& content) {
    dir.write(name, [&](const std::string& path) { writeTextAtomically(path, content); });
  };
  OptimizeOptions cli;
  cli.pictures = f.pictures;
  cli.threads = f.threads;
  auto picture = [&](const auto& mesh, int iteration, double energy, const std::string& name,
                     const std::string& what) {
    PictureOptions p;
    writePicture(cli, dir, s.description, name.c_str(), iteration, p,
                 [&](const PictureOptions& q, const std::string& path) {
                   PictureOptions r = q;
                   r.title = s.description + ", " + what;
                   D::picture(mesh, iteration, energy, r, path);
                 });
  };

  const auto [initialMin, initialHistogram] = D::quality(s.mesh);
  std::vector<EnergyRun> runs;
  for (const std::string& energy : f.energies) {
    cli.energy = energy;
    typename D::Optimizer optimizer(s.mesh, optimizerOptions<typename D::Options>(cli));
    EnergyRun run;
    run.energy = energy;
    run.iteration.push_back(0);
    run.hyperbolic.push_back(optimizer.energy());
    run.minAngle.push_back(initialMin);
    for (int k = 1; k <= f.iters && !optimizer.converged(); ++k) {
      const auto record = optimizer.iterate();
      run.iteration.push_back(k);
      run.hyperbolic.push_back(record.energy);
      run.minAngle.push_back(D::quality(optimizer.mesh()).first);
    }
    run.converged = optimizer.converged();
    run.histogram = D::quality(optimizer.mesh()).second;
    const int iterations = int(run.iteration.size()) - 1;
    const std::string what = energy + " energy, iteration " + std::to_string(iterations);
    picture(optimizer.mesh(), iterations, optimizer.energy(), "mesh_" + energy, what);
    if constexpr (Dim == 2)
      text("mesh_" + energy + ".svg", render::svgMesh(svgOf(optimizer.mesh(), s.description + ", " + what)));
    std::fprintf(stderr, "%s: %d iterations%s, min %s %.3f deg (from %.3f)\n", energy.c_str(), iterations,
                 run.converged ? " (converged)" : "", D::angle, run.minAngle.back(), initialMin);
    runs.push_back(std::move(run));
  }
  picture(s.mesh, 0, runs.front().hyperbolic.front(), "mesh_initial", "iteration 0");
  if constexpr (Dim == 2)
    text("mesh_initial.svg", render::svgMesh(svgOf(s.mesh, s.description + ", iteration 0")));

  render::SvgPlot energyPlot{
      s.description + ": hyperbolic energy against iteration", "iteration", "hyperbolic energy", {}, false};
  render::SvgPlot anglePlot{s.description + ": smallest " + D::angle + " against iteration",
                            "iteration",
                            std::string("min ") + D::angle + " (deg)",
                            {},
                            false};
  render::SvgHistogram histogram{s.description + ": " + D::angle + "s, iteration 0 and after each energy",
                                 std::string(D::angle) + " (deg)",
                                 0.0,
                                 2.0,
                                 {}};
  histogram.series.push_back({"iteration 0", {}, merged(initialHistogram, 2)});
  for (const auto& r : runs) {
    energyPlot.series.push_back({r.energy, r.iteration, r.hyperbolic});
    anglePlot.series.push_back({r.energy, r.iteration, r.minAngle});
    histogram.series.push_back({r.energy, {}, merged(r.histogram, 2)});
  }
  auto png = [&](const std::string& name, const render::Image& image) {
    if (f.pictures)
      dir.write(name, [&](const std::string& path) { render::writePng(image, path); });
  };
  text("energy.svg", render::svgLinePlot(energyPlot));
  png("energy.png", render::linePlotImage(energyPlot));
  text("energy.csv", csvOfRuns(runs, false));
  text("min_angle.svg", render::svgLinePlot(anglePlot));
  png("min_angle.png", render::linePlotImage(anglePlot));
  text("min_angle.csv", csvOfRuns(runs, true));
  text("angles.svg", render::svgHistogram(histogram));
  png("angles.png", render::histogramImage(histogram));
  text("angles.csv", csvOfHistograms(initialHistogram, runs));
  dir.commit({});
  std::cout << "wrote the figures of " << s.description << " to " << outDir << "\n";
  return 0;
}

} // namespace

int runFigures(const SceneOptions& scene, const FigureOptions& f, const std::string& outDir) {
  if (f.energies.empty())
    throw InputError("--energy: name at least one of hyperbolic, odt, cvt (or all)");
  for (const auto& e : f.energies)
    parseEnergy(e); // a bad name is a usage error before anything is written
  if (sceneDimension(scene) == 3)
    return figures<3>(loadScene3(scene), f, outDir);
  return figures<2>(loadScene2(scene), f, outDir);
}

} // namespace vdt
