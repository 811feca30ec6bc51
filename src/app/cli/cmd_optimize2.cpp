#include "app/cli/commands.h"

#include "app/cli/optimize_run.h"
#include "app/cli/picture.h"
#include "app/cli/report_json.h"
#include "core/base/errors.h"
#include "core/io/mesh_io2.h"
#include "core/tri/validate2.h"
#include "optim/polish/polish2.h"
#include "optim/report/boundary_shape.h"
#include "optim/scheme/hull_refine2.h"
#include "optim/scheme/optimizer2.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

namespace vdt {
namespace {

void checkOptions(const OptimizeOptions& o) {
  if (o.boundary == "slide" && (o.scheme != "fast" || o.energy != "hyperbolic"))
    throw InputError("--boundary slide needs the fast scheme and the hyperbolic energy");
  if (o.iters < 0)
    throw InputError("--iters must be >= 0");
  if (!(o.tol >= 0.0))
    throw InputError("--tol must be >= 0");
  if (o.threads < 0)
    throw InputError("--threads must be >= 0");
}

} // namespace

int runOptimize2(const SceneOptions& scene, const OptimizeOptions& opts, const std::string& outDir) {
  checkOptions(opts);
  if (sceneDimension(scene) == 3)
    return runOptimize3(scene, opts, outDir);
  const std::string ext = meshExtension(opts.format, "a 2D mesh", {"off", "obj", "ply", "msh"});
  OutputFolder dir(outDir); // after the options are checked: a usage error leaves no folder

  SceneMesh2 s = loadScene2(scene);
  std::vector<glm::dvec2> points;
  for (auto v : s.mesh.vertices())
    points.push_back(pos2(s.mesh, v));
  checkThesisStep(opts, std::ldexp(boundingDiagonal(points), -s.scaleExponent)); // in the input's units
  if (scene.delaunay != "incremental")
    std::cerr << "note: --delaunay " << scene.delaunay
              << " applies to 3D; 2D meshes are built incrementally\n";
  if (opts.escape)
    std::cerr << "note: --escape (sliver escape) applies to 3D\n";
  const int k = s.scaleExponent;
  auto o = inMeshUnits(optimizerOptions<Optimizer2Options>(opts), opts, k);
  o.slideCurved = s.domain; // a mesh's curved boundary samples a shape; a point cloud's hull does not
  Mesh2 inUnits;
  dir.write("before" + ext,
            [&](const std::string& path) { writeMesh2(path, inInputUnits(s.mesh, k, inUnits), opts.msh); });
  auto picture = [&](const Mesh2& mesh, int iteration, double energy, const char* name) {
    writePicture(opts, dir, s.description, name, iteration, {},
                 [&](const PictureOptions& p, const std::string& path) {
                   writeMeshPicture2(mesh, iteration, energy, p, path);
                 });
  };
  const Quality2 before = evaluate2(s.mesh);
  const BoundaryShape boundaryBefore = boundaryShape(s.mesh);
  RunReport report;
  report.dim = 2;
  report.scene = s.description;
  for (auto v : s.mesh.vertices())
    report.boundaryVertices += s.mesh.is_boundary(v) ? 1 : 0;
  report.vertices = s.mesh.n_vertices();

  picture(s.mesh, 0, before.energy, "before");
  // --refine-hull: a point cloud's hull only (a mesh's boundary is its
  // domain's own). The input is kept for the never-worse rule below.
  std::optional<Mesh2> unrefined;
  HullRefineReport2 hull;
  if (opts.refineHull && s.domain) {
    std::cerr << "note: --refine-hull applies to point clouds; " << s.description
              << " is a mesh, whose boundary stays as it is\n";
  } else if (opts.refineHull) {
    unrefined = s.mesh;
    hull = refineHull2(s.mesh);
    if (!opts.quiet)
      std::fprintf(stderr,
                   "refine hull: %zu interior %s moved onto %zu hull %s (spacing %.3g; %zu long %s kept "
                   "whole)\n",
                   hull.verticesMoved, hull.verticesMoved == 1 ? "vertex" : "vertices", hull.edgesSplit,
                   hull.edgesSplit == 1 ? "edge" : "edges", std::ldexp(hull.spacing, -k), hull.edgesKept,
                   hull.edgesKept == 1 ? "edge" : "edges");
  }
  // A domain's boundary need not be convex: the check asks for the boundary
  // to be closed, the area filled and the mesh constrained Delaunay.
  const ValidateOptions check{.requireDelaunay = true, .requireConvexHull = !s.domain};
  // With --polish the restarts keep the run whose polished mesh has the
  // largest smallest angle: that mesh is what is delivered, and the run of
  // highest energy is seldom the one the polish takes furthest.
  auto polishedMinAngle = [](const Optimizer2& optimizer) {
    Mesh2 copy = optimizer.mesh();
    return polish2(copy).minAngleAfter;
  };
  auto ascend = [&](Optimizer2& optimizer) {
    return runOptimizer(
        optimizer, opts, scene.seed, [&](const Mesh2& mesh) { return validate2(mesh, check).firstProblem(); },
        [](const IterationRecord2&) { return ""; }, [](Optimizer2&) {}, k, polishedMinAngle,
        opts.polish ? "polished min angle" : nullptr);
  };
  auto optimizer = std::make_unique<Optimizer2>(std::move(s.mesh), o);
  IterationsRun run = ascend(*optimizer);
  // The never-worse floor is the mesh the optimiser started from; after
  // --refine-hull that is not the input, so the input's worst angle is
  // checked here, and the input optimised as it is where it was not kept.
  if (unrefined && hull.verticesMoved > 0) {
    if (const double worst = evaluate2(optimizer->mesh()).angleMinDeg; worst < before.angleMinDeg) {
      std::cerr << "note: --refine-hull: the smallest angle " << worst << "° is below the input's "
                << before.angleMinDeg << "°; optimising the input's own hull instead\n";
      optimizer = std::make_unique<Optimizer2>(std::move(*unrefined), o);
      run = ascend(*optimizer);
      hull = HullRefineReport2{};
    }
  }
  // --polish: on a copy; in 2D it keeps the mesh (constrained) Delaunay.
  const Mesh2* finalMesh = &optimizer->mesh();
  Mesh2 polished;
  PolishReport2 polish;
  if (opts.polish) {
    polished = optimizer->mesh();
    polish = polish2(polished);
    finalMesh = &polished;
    if (opts.check)
      if (const std::string problem = validate2(polished, check).firstProblem(); !problem.empty())
        throw std::logic_error("mesh invalid after the polish: " + problem);
    if (!opts.quiet)
      std::fprintf(stderr,
                   "polish: min angle %.6g° -> %.6g°, triangles below %g° %zu -> %zu, %zu vertex moves "
                   "and %zu flips in %d rounds (%.3g s); the mesh stays Delaunay\n",
                   polish.minAngleBefore, polish.minAngleAfter, PolishOptions2{}.targetDeg,
                   polish.belowTargetBefore, polish.belowTargetAfter, polish.moves, polish.flips,
                   polish.rounds, polish.seconds);
  }
  if (opts.boundary == "slide" && !opts.quiet)
    std::fprintf(stderr,
                 "boundary slide: %zu boundary vertices slide along straight sides and smooth curves\n",
                 optimizer->slidingVertices());
  const Quality2 after = evaluate2(*finalMesh);
  const BoundaryShape boundaryAfter = boundaryShape(*finalMesh);

  dir.write("after" + ext, [&](const std::string& path) {
    writeMesh2(path, inInputUnits(*finalMesh, k, inUnits), opts.msh);
  });
  picture(*finalMesh, optimizer->iterations(), opts.polish ? after.energy : optimizer->energy(), "after");
  report.iterations = optimizer->iterations();
  report.converged = optimizer->converged();
  report.stopReason =
      optimizer->converged() ? stopReasonText(optimizer->stopReason()) : "the iteration limit";
  report.finalStep = std::ldexp(optimizer->thesisStep(), -k);
  report.seconds = run.seconds;
  report.energyBefore = before.energy;
  report.energyAfter = after.energy;
  nlohmann::json stats = runStats(report, opts, toJson(before), toJson(after));
  stats["boundary"] = toJson(boundaryBefore, boundaryAfter, "area");
  measureInInputUnits(stats["boundary"], "area_before", 2, k);
  measureInInputUnits(stats["boundary"], "area_after", 2, k);
  stats["domain"] = s.domain;
  stats["boundary"]["sliding_vertices"] = optimizer->slidingVertices();
  if (opts.refineHull)
    stats["refine_hull"] = {{"vertices_moved", hull.verticesMoved},
                            {"edges_split", hull.edgesSplit},
                            {"long_edges_kept", hull.edgesKept},
                            {"spacing", std::ldexp(hull.spacing, -k)}};
  stats["restarts"] = toJson(run.restarts);
  if (opts.polish)
    stats["polish"] = {{"delaunay_kept", after.delaunay},
                       {"target_deg", PolishOptions2{}.targetDeg},
                       {"min_angle_before", polish.minAngleBefore},
                       {"min_angle_after", polish.minAngleAfter},
                       {"below_target_before", polish.belowTargetBefore},
                       {"below_target_after", polish.belowTargetAfter},
                       {"moves", polish.moves},
                       {"flips", polish.flips},
                       {"rounds", polish.rounds},
                       {"seconds", polish.seconds}};
  writeRunFiles(dir, run.history, stats);
  dir.commit(optimizeOutputNames());
  printOptimized(report) << ", min angle " << before.angleMinDeg << "° -> " << after.angleMinDeg
                         << "°; wrote " << outDir << "\n";
  return 0;
}

} // namespace vdt
