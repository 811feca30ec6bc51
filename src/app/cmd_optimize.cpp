#include "commands.h"

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/mesh_io2d.h"
#include "core/validate2d.h"
#include "picture.h"
#include "optim/optimizer2d.h"
#include "report_json.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace vdt {
namespace {

void checkOptions(const OptimizeOptions& o) {
  if (o.energy != "hyperbolic")
    throw NotImplementedError("--energy " + o.energy +
                              " is not available yet; only hyperbolic is implemented");
  if (o.boundary != "fixed")
    throw NotImplementedError("--boundary " + o.boundary +
                              " is not available yet; boundary vertices stay fixed");
  if (o.iters < 0)
    throw InputError("--iters must be >= 0");
  if (!(o.tol >= 0.0))
    throw InputError("--tol must be >= 0");
  if (o.threads < 0)
    throw InputError("--threads must be >= 0");
}

} // namespace

std::string historyHeader() { return "iteration,energy,max_displacement,flips,seconds\n"; }

std::string historyRow(int iteration, double energy, double maxDisplacement, std::size_t flips, double seconds) {
  char line[160];
  std::snprintf(line, sizeof line, "%d,%.17g,%.17g,%zu,%.6f\n", iteration, energy, maxDisplacement, flips,
                seconds);
  return line;
}

std::filesystem::path prepareOutputDirectory(const std::string& outDir) {
  std::error_code ec;
  std::filesystem::create_directories(outDir, ec);
  if (ec)
    throw InputError("cannot create output directory " + outDir + ": " + ec.message());
  return std::filesystem::path(outDir);
}

int runOptimize(const SceneOptions& scene, const OptimizeOptions& opts, const std::string& outDir) {
  checkOptions(opts);
  if (sceneDimension(scene) == 3)
    return runOptimize3(scene, opts, outDir);
  Optimizer2Options o;
  o.scheme = parseScheme(opts.scheme);
  o.step = opts.step;
  o.tol = opts.tol;
  o.threads = opts.threads;
  const std::string format = opts.format.empty() ? "off" : opts.format;
  if (format != "off" && format != "obj" && format != "ply")
    throw InputError("--format " + format + ": a 2D mesh is written as off, obj or ply");
  const std::string ext = "." + format;
  const std::filesystem::path dir = prepareOutputDirectory(outDir);

  SceneMesh s = loadScene(scene);
  if (scene.delaunay != "incremental")
    std::cerr << "note: --delaunay " << scene.delaunay
              << " applies to 3D; 2D meshes are built incrementally\n";
  writeMesh2(s.mesh, (dir / ("before" + ext)).string());
  auto picture = [&](const Mesh2& mesh, int iteration, double energy, const char* name) {
    if (!opts.pictures) return;
    PictureOptions p;
    p.title = s.description + ", " + name + ": iteration " + std::to_string(iteration);
    try {
      writeMeshPicture(mesh, iteration, energy, p, (dir / (std::string(name) + ".png")).string());
    } catch (const std::runtime_error& e) { // no GL context: the numbers are still worth having
      std::cerr << "warning: " << name << ".png not written: " << e.what() << "\n";
    }
  };
  const Quality2 before = evaluate2d(s.mesh);
  std::size_t boundary = 0;
  for (auto v : s.mesh.vertices())
    boundary += s.mesh.is_boundary(v) ? 1 : 0;
  const std::size_t vertices = s.mesh.n_vertices();

  Optimizer2 optimizer(std::move(s.mesh), o);
  picture(optimizer.mesh(), 0, optimizer.energy(), "before");
  std::string history = historyHeader();
  history += historyRow(0, optimizer.energy(), 0.0, 0, 0.0);
  const auto start = std::chrono::steady_clock::now();
  auto lastReport = start;
  for (int k = 0; k < opts.iters && !optimizer.converged(); ++k) {
    const IterationRecord r = optimizer.iterate();
    if (opts.check) {
      const Validation2 v = validateMesh2(optimizer.mesh());
      if (!v.valid)
        throw std::logic_error("mesh invalid after iteration " + std::to_string(r.iteration) + ": " +
                               v.problem);
    }
    history += historyRow(r.iteration, r.energy, r.maxDisplacement, r.flips, r.seconds);
    const auto now = std::chrono::steady_clock::now();
    if (!opts.quiet &&
        (now - lastReport > std::chrono::seconds(1) || optimizer.converged() || k + 1 == opts.iters)) {
      std::fprintf(stderr, "iteration %d  energy %.12g  max move %.3g  flips %zu\n", r.iteration, r.energy,
                   r.maxDisplacement, r.flips);
      lastReport = now;
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const Quality2 after = evaluate2d(optimizer.mesh());

  writeMesh2(optimizer.mesh(), (dir / ("after" + ext)).string());
  picture(optimizer.mesh(), optimizer.iterations(), optimizer.energy(), "after");
  writeTextAtomically((dir / "history.csv").string(), history);
  nlohmann::json stats = {
      {"dim", 2},
      {"vertices", vertices},
      {"boundary_vertices", boundary},
      {"iterations", optimizer.iterations()},
      {"seconds", seconds},
      {"converged", optimizer.converged()},
      {"scheme", opts.scheme},
      {"energy", opts.energy},
      {"scene", s.description},
      {"before", toJson(before)},
      {"after", toJson(after)},
  };
  writeTextAtomically((dir / "stats.json").string(), stats.dump(2) + "\n");
  std::cout << "optimized " << s.description << ": " << optimizer.iterations() << " iterations in " << seconds
            << " s, energy " << before.energy << " -> " << after.energy
            << (optimizer.converged() ? " (converged)" : " (iteration limit)") << ", min angle "
            << before.angleMinDeg << "° -> " << after.angleMinDeg << "°; wrote " << outDir << "\n";
  return 0;
}

} // namespace vdt
