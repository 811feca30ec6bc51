// `vdt optimize` on a 3D scene: the tetrahedral counterpart of cmd_optimize.cpp.
#include "commands.h"

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/mesh_io3d.h"
#include "core/validate3d.h"
#include "optim/evaluate3d.h"
#include "optim/optimizer3d.h"
#include "picture.h"
#include "report_json.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace vdt {

int runOptimize3(const SceneOptions& scene, const OptimizeOptions& opts, const std::string& outDir) {
  Optimizer3Options o;
  o.scheme = parseScheme(opts.scheme);
  o.step = opts.step;
  o.tol = opts.tol;
  o.threads = opts.threads;
  const std::string format = opts.format.empty() ? "mesh" : opts.format;
  if (format != "mesh" && format != "ele" && format != "vtk")
    throw InputError("--format " + format + ": a 3D mesh is written as mesh, ele or vtk");
  const std::string ext = "." + format;
  const std::filesystem::path dir = prepareOutputDirectory(outDir);

  SceneMesh3 s = loadScene3(scene);
  if (!opts.quiet)
    std::fprintf(stderr, "Delaunay (%s) of %s: %zu tets in %.3f s\n", scene.delaunay.c_str(), s.description.c_str(),
                 s.mesh.finiteTetCount(), s.seconds);
  const TetMesh beforeMesh = s.mesh.toTetMesh();
  writeTetMesh((dir / ("before" + ext)).string(), beforeMesh);
  auto picture = [&](const TetMesh& mesh, int iteration, const char* name) {
    if (!opts.pictures) return;
    PictureOptions p;
    p.colorBy = "min-dihedral";
    p.title = s.description + ", " + name + ": iteration " + std::to_string(iteration);
    try {
      writeTetMeshPicture(mesh, p, (dir / (std::string(name) + ".png")).string());
    } catch (const std::runtime_error& e) { // no GL context: the numbers are still worth having
      std::cerr << "warning: " << name << ".png not written: " << e.what() << "\n";
    }
  };
  const Quality3 before = evaluate3d(s.mesh);
  std::size_t boundary = 0;
  for (VertexId v = 0; v < s.mesh.vertexCount(); ++v) boundary += s.mesh.isBoundary(v) ? 1 : 0;
  const std::size_t vertices = s.mesh.vertexCount();
  picture(beforeMesh, 0, "before");

  Optimizer3 optimizer(std::move(s.mesh), o);
  std::string history = historyHeader();
  history += historyRow(0, optimizer.energy(), 0.0, 0, 0.0);
  const auto start = std::chrono::steady_clock::now();
  auto lastReport = start;
  std::size_t stuck = 0, stuckFaces = 0;
  for (int k = 0; k < opts.iters && !optimizer.converged(); ++k) {
    const IterationRecord3 r = optimizer.iterate();
    stuck += r.stuckRepairs;
    stuckFaces += r.stuckFaces;
    if (opts.check) {
      const Validation3 v = validate(optimizer.mesh());
      if (!v.ok)
        throw std::logic_error("mesh invalid after iteration " + std::to_string(r.iteration) + ": " +
                               (v.problems.empty() ? std::string("?") : v.problems.front()));
    }
    history += historyRow(r.iteration, r.energy, r.maxDisplacement, r.flips, r.seconds);
    const auto now = std::chrono::steady_clock::now();
    if (!opts.quiet &&
        (now - lastReport > std::chrono::seconds(1) || optimizer.converged() || k + 1 == opts.iters)) {
      std::fprintf(stderr, "iteration %d  energy %.12g  max move %.3g  flips %zu%s\n", r.iteration, r.energy,
                   r.maxDisplacement, r.flips, r.stuckRepairs > 0 ? "  (flips stuck: rebuilt)" : "");
      lastReport = now;
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const Quality3 after = evaluate3d(optimizer.mesh());
  const TetMesh afterMesh = optimizer.mesh().toTetMesh();

  writeTetMesh((dir / ("after" + ext)).string(), afterMesh);
  picture(afterMesh, optimizer.iterations(), "after");
  writeTextAtomically((dir / "history.csv").string(), history);
  const RepairCounts3& rc = optimizer.repairCounts();
  nlohmann::json stats = {
      {"dim", 3},
      {"vertices", vertices},
      {"boundary_vertices", boundary},
      {"iterations", optimizer.iterations()},
      {"seconds", seconds},
      {"converged", optimizer.converged()},
      {"scheme", opts.scheme},
      {"energy", opts.energy},
      {"delaunay_construction", scene.delaunay},
      {"scene", s.description},
      {"repair",
       {{"flip_repairs", rc.flipRepairs},
        {"rebuilds", rc.rebuilds},
        {"stuck_faces", stuckFaces},
        {"flips_2_3", rc.flips23},
        {"flips_3_2", rc.flips32},
        {"flips_4_4", rc.flips44},
        {"rejected_moves", rc.rejectedMoves}}},
      {"before", toJson(before)},
      {"after", toJson(after)},
  };
  writeTextAtomically((dir / "stats.json").string(), stats.dump(2) + "\n");
  std::cout << "optimized " << s.description << ": " << optimizer.iterations() << " iterations in " << seconds
            << " s, energy " << before.energy << " -> " << after.energy
            << (optimizer.converged() ? " (converged)" : " (iteration limit)") << ", min dihedral "
            << before.dihedralMinDeg << "° -> " << after.dihedralMinDeg << "°, tets with min dihedral < 10°: "
            << before.fracMinDihedralLt10 * 100.0 << "% -> " << after.fracMinDihedralLt10 * 100.0 << "%; wrote "
            << outDir << "\n";
  (void)stuck;
  return 0;
}

} // namespace vdt
