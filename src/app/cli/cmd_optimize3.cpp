// `vdt optimize` on a 3D scene: the tetrahedral counterpart of cmd_optimize2.cpp.
#include "app/cli/commands.h"

#include "app/cli/optimize_run.h"
#include "app/cli/picture.h"
#include "app/cli/report_json.h"
#include "core/io/mesh_io3.h"
#include "core/tet/tet_groups.h"
#include "core/tet/validate3.h"
#include "optim/polish/polish3.h"
#include "optim/report/boundary_shape.h"
#include "optim/report/evaluate3.h"
#include "optim/scheme/optimizer3.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace vdt {
namespace {

// The mesh of a scene scaled by 2^k, written in the input's coordinates
// (the copy scaled, the mesh kept for the pictures and measures).
void writeInInputUnits(const std::string& path, const TetMesh& mesh, int k, const MshOptions& msh) {
  if (k == 0)
    return writeMesh3(path, mesh, nullptr, msh);
  TetMesh copy = mesh;
  toInputUnits(copy, k);
  writeMesh3(path, copy, nullptr, msh);
}

} // namespace

int runOptimize3(const SceneOptions& scene, const OptimizeOptions& opts, const std::string& outDir) {
  const std::string ext = meshExtension(opts.format, "a 3D mesh", {"mesh", "ele", "vtk", "msh"});
  OutputFolder dir(outDir); // after the options are checked: a usage error leaves no folder

  SceneMesh3 s = loadScene3(scene);
  checkThesisStep(opts, std::ldexp(boundingDiagonal(s.mesh.points()), -s.scaleExponent)); // input units
  if (!opts.quiet && s.domain)
    std::fprintf(stderr, "%s: %zu tets, taken as they are (%.3f s)\n", s.description.c_str(),
                 s.mesh.finiteTetCount(), s.seconds);
  else if (!opts.quiet)
    std::fprintf(stderr, "Delaunay (%s) of %s: %zu tets in %.3f s\n", scene.delaunay.c_str(),
                 s.description.c_str(), s.mesh.finiteTetCount(), s.seconds);
  const int k = s.scaleExponent;
  auto o = inMeshUnits(optimizerOptions<Optimizer3Options>(opts), opts, k);
  o.slideCurved = s.domain; // a mesh's curved boundary samples a shape; a point cloud's hull does not
  TetMesh beforeMesh = s.mesh.toTetMesh();
  carryGroups(s.groups, beforeMesh);
  dir.write("before" + ext,
            [&](const std::string& path) { writeInInputUnits(path, beforeMesh, k, opts.msh); });
  auto picture = [&](const TetMesh& mesh, int iteration, const char* name) {
    PictureOptions p;
    p.colorBy = "min-dihedral";
    writePicture(opts, dir, s.description, name, iteration, p,
                 [&](const PictureOptions& q, const std::string& path) { writeMeshPicture3(mesh, q, path); });
  };
  const Quality3 before = evaluate3(s.mesh);
  RunReport report;
  report.dim = 3;
  report.scene = s.description;
  for (VertexId v = 0; v < s.mesh.vertexCount(); ++v)
    report.boundaryVertices += s.mesh.isOnHull(v) ? 1 : 0;
  report.vertices = s.mesh.vertexCount();
  picture(beforeMesh, 0, "before");

  const BoundaryShape boundaryBefore = boundaryShape(beforeMesh);
  Optimizer3 optimizer(std::move(s.mesh), o);
  std::size_t stuckFaces = 0;
  // A domain's boundary is a constraint, not a convex hull, and its interior
  // faces may stay illegal where flips get stuck (counted in stats.json's
  // repair.stuck_faces and after.not_delaunay_faces): the check asks for a
  // valid complex that fills its boundary.
  const ValidateOptions check{.requireDelaunay = !s.domain, .requireConvexHull = !s.domain};
  std::string note;
  std::vector<EscapeReport3> escapes; // --escape: one per run, the first run's first
  IterationsRun run = runOptimizer(
      optimizer, opts, scene.seed,
      [&](const TetComplex& mesh) { return validate3(mesh, check).firstProblem(); },
      [&](const IterationRecord3& r) {
        stuckFaces += r.stuckFaces;
        if (r.stuckRepairs == 0)
          return "";
        note = s.domain ? "  (flips stuck: " + std::to_string(r.stuckFaces) + " faces left not Delaunay)"
                        : "  (flips stuck: rebuilt)";
        return note.c_str();
      },
      [&](Optimizer3& finished) {
        if (opts.escape)
          escapes.push_back(finished.escapeSlivers());
      },
      k);
  EscapeReport3 escape;
  if (opts.escape) {
    // The escape of the run kept (with restarts, each run had its own
    // before the runs were compared).
    escape = escapes.at(static_cast<std::size_t>(run.restarts.bestRun));
    if (!opts.quiet && !escape.ran)
      std::fprintf(stderr, "sliver escape: not on a domain (its constraints need not stay Delaunay)\n");
    else if (!opts.quiet)
      std::fprintf(
          stderr,
          "sliver escape: interior slivers %zu -> %zu (tets below 10° with a free vertex %zu -> %zu), "
          "%zu of %zu moves kept, energy %.12g -> %.12g (%.3g s)\n",
          escape.interiorSliversBefore, escape.interiorSliversAfter, escape.movableSliversBefore,
          escape.movableSliversAfter, escape.movesAccepted, escape.movesTried, escape.energyBefore,
          escape.energyAfter, escape.seconds);
  }
  if (opts.boundary == "slide" && !opts.quiet)
    std::fprintf(
        stderr,
        "boundary slide: %zu boundary vertices slide within flat facets, along creases and on smooth curved "
        "parts\n",
        optimizer.slidingVertices());
  // --polish: on a copy (the optimiser's mesh stays the Delaunay one it made).
  const TetComplex* finalMesh = &optimizer.mesh();
  TetComplex polished;
  PolishReport3 polish;
  if (opts.polish) {
    polished = optimizer.mesh();
    polish = polish3(polished);
    finalMesh = &polished;
    if (opts.check)
      if (const std::string problem =
              validate3(polished, {.requireDelaunay = false, .requireConvexHull = !s.domain}).firstProblem();
          !problem.empty())
        throw std::logic_error("mesh invalid after the polish: " + problem);
    if (!opts.quiet)
      std::fprintf(
          stderr,
          "polish: min dihedral %.6g° -> %.6g°, max %.6g° -> %.6g°, tets outside [%g°, %g°] %zu -> %zu, "
          "%zu flips and %zu vertex moves in %d rounds (%.3g s); the mesh is no longer Delaunay\n",
          polish.minDihedralBefore, polish.minDihedralAfter, polish.maxDihedralBefore,
          polish.maxDihedralAfter, PolishOptions3{}.targetDeg, 180.0 - PolishOptions3{}.targetDeg,
          polish.belowTargetBefore, polish.belowTargetAfter, polish.flips, polish.moves, polish.rounds,
          polish.seconds);
  }
  const Quality3 after = evaluate3(*finalMesh);
  TetMesh afterMesh = finalMesh->toTetMesh();
  if (const std::size_t dropped = carryGroups(s.groups, afterMesh))
    std::cerr << "warning: " << dropped << " tagged triangles of " << s.description
              << " are no longer faces of the mesh and are not written\n";
  const BoundaryShape boundaryAfter = boundaryShape(afterMesh);

  dir.write("after" + ext, [&](const std::string& path) { writeInInputUnits(path, afterMesh, k, opts.msh); });
  picture(afterMesh, optimizer.iterations(), "after");
  report.iterations = optimizer.iterations();
  report.converged = optimizer.converged();
  report.stopReason = optimizer.converged() ? stopReasonText(optimizer.stopReason()) : "the iteration limit";
  report.finalStep = std::ldexp(optimizer.thesisStep(), -k);
  report.seconds = run.seconds;
  report.energyBefore = before.energy;
  report.energyAfter = after.energy;
  const RepairCounts3& rc = optimizer.repairCounts();
  nlohmann::json stats = runStats(report, opts, toJson(before), toJson(after));
  stats["delaunay_construction"] = scene.delaunay;
  stats["repair"] = {{"flip_repairs", rc.flipRepairs},
                     {"rebuilds", rc.rebuilds},
                     {"stuck_faces", stuckFaces},
                     {"flips_2_3", rc.flips23},
                     {"flips_3_2", rc.flips32},
                     {"flips_4_4", rc.flips44},
                     {"rejected_moves", rc.rejectedMoves},
                     {"steps_held_back", rc.heldBack}};
  stats["boundary"] = toJson(boundaryBefore, boundaryAfter, "volume");
  measureInInputUnits(stats["boundary"], "volume_before", 3, k);
  measureInInputUnits(stats["boundary"], "volume_after", 3, k);
  stats["domain"] = s.domain;
  stats["boundary"]["sliding_vertices"] = optimizer.slidingVertices();
  if (opts.polish)
    stats["polish"] = {{"delaunay_kept", after.delaunay},
                       {"target_deg", PolishOptions3{}.targetDeg},
                       {"min_dihedral_before", polish.minDihedralBefore},
                       {"min_dihedral_after", polish.minDihedralAfter},
                       {"max_dihedral_before", polish.maxDihedralBefore},
                       {"max_dihedral_after", polish.maxDihedralAfter},
                       {"outside_target_before", polish.belowTargetBefore},
                       {"outside_target_after", polish.belowTargetAfter},
                       {"flips", polish.flips},
                       {"moves", polish.moves},
                       {"rounds", polish.rounds},
                       {"seconds", polish.seconds}};
  stats["restarts"] = toJson(run.restarts);
  if (opts.escape)
    stats["escape"] = {{"ran", escape.ran},
                       {"slivers_before", escape.interiorSliversBefore},
                       {"slivers_after", escape.interiorSliversAfter},
                       {"movable_slivers_before", escape.movableSliversBefore},
                       {"movable_slivers_after", escape.movableSliversAfter},
                       {"moves_tried", escape.movesTried},
                       {"moves_accepted", escape.movesAccepted},
                       {"energy_before", escape.energyBefore},
                       {"energy_after", escape.energyAfter},
                       {"seconds", escape.seconds},
                       {"runs", escapes.size()}};
  writeRunFiles(dir, run.history, stats);
  dir.commit(optimizeOutputNames());
  printOptimized(report) << ", min dihedral " << before.dihedralMinDeg << "° -> " << after.dihedralMinDeg
                         << "°, tets with min dihedral < 10°: " << before.fracMinDihedralLt10 * 100.0
                         << "% -> " << after.fracMinDihedralLt10 * 100.0 << "%; wrote " << outDir << "\n";
  return 0;
}

} // namespace vdt
