#include "app/cli/cli.h"

#include "app/cli/commands.h"
#include "app/gui/viewer.h"
#include "core/base/atomic_file.h"
#include "core/base/errors.h"
#include "core/base/signal_cleanup.h"
#include "core/base/thread_limit.h"
#include "core/io/text_write.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <iostream>
#include <new>
#include <string>
#include <vector>

namespace vdt {
namespace {

// --msh-version and --msh-binary: how a .msh output is written (Gmsh's own
// -format msh41|msh22 and -bin).
struct MshArgs {
  std::string version = "4.1";
  bool binary = false;
  MshOptions options() const {
    return {version == "2.2" ? MshOptions::Version::V22 : MshOptions::Version::V41, binary};
  }
};

void addMshOptions(CLI::App& cmd, MshArgs& msh) {
  cmd.add_option("--msh-version", msh.version, "Gmsh .msh output: 4.1 (Gmsh's default) or 2.2")
      ->capture_default_str()
      ->check(CLI::IsMember({"4.1", "2.2"}));
  cmd.add_flag("--msh-binary", msh.binary,
               "Gmsh .msh output in binary (native little-endian, as Gmsh writes it)");
}

// SPEC §1.5: the fast scheme's step is a fraction of the local edge length,
// and a step beyond the edge itself is only undone by the line search. The
// thesis' ε is in mesh units: runOptimize checks it against the mesh's size.
constexpr double kFastStepMin = 1e-9, kFastStepMax = 1.0;

std::string formatNumber(double v) {
  std::string text;
  text::appendNumber(text, v);
  return text;
}

void checkStep(const std::string& scheme, double step) {
  if (scheme == "fast" && step != 0.0 && (step < kFastStepMin || step > kFastStepMax))
    throw InputError("--step " + formatNumber(step) + ": the fast scheme's step is a fraction of the local " +
                     "edge length, from " + formatNumber(kFastStepMin) + " to " + formatNumber(kFastStepMax));
}

// Refused before a window opens: a screenshot larger than any picture vdt
// draws (16384 a side, --size's limit) would fail only after every frame
// has run. window_session.cpp checks the GL's own limit as well.
void checkScreenshotSize(const ViewerOptions& v) {
  const long w = long(v.width) * v.screenshotScale, h = long(v.height) * v.screenshotScale;
  if (!v.screenshot.empty() && (w > kMaxPictureSide || h > kMaxPictureSide))
    throw InputError("--size " + std::to_string(v.width) + "x" + std::to_string(v.height) +
                     " with --screenshot-scale " + std::to_string(v.screenshotScale) + " makes a " +
                     std::to_string(w) + "x" + std::to_string(h) + " screenshot; at most " +
                     std::to_string(kMaxPictureSide) + " pixels a side");
}

// --step: CLI11's PositiveNumber lets NaN through and words its range with
// DBL_MAX in full (309 digits). A denormal step moves nothing.
CLI::Validator stepNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0.0;
        const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
        if (r.ec == std::errc() && r.ptr == text.data() + text.size() && std::isnormal(v) && v > 0.0)
          return "";
        return "'" + text.substr(0, 40) + "': expected a positive number (at least 2.2e-308)";
      },
      "POSITIVE");
}

int runCommand(int argc, char** argv) {
  CLI::App app{"vdt: Delaunay meshes optimised by the hyperbolic-volume energy"};
  app.require_subcommand(0, 1);

  SceneOptions scene;
  std::string out, file;
  OptimizeOptions opt;
  MshArgs msh;

  auto* gui = app.add_subcommand("gui", "The visualiser (the default): a live window over the optimiser");
  addSceneOptions(*gui, scene);
  ViewerOptions viewer;
  std::string windowSize = "1280x800";
  gui->add_option("--frames", viewer.frames, "Run this many frames, then exit (for scripts)")
      ->check(CLI::PositiveNumber);
  gui->add_option("--ui-scale", viewer.uiScale,
                  "Lecture mode: panels, text and overlays this many times larger (Tab hides the panels)")
      ->capture_default_str()
      ->check(CLI::Range(0.5, 4.0));
  gui->add_option("--until-iteration", viewer.untilIteration,
                  "Run exactly K iterations, show iteration K, save --screenshot if given, exit (the same "
                  "picture every time)")
      ->check(CLI::NonNegativeNumber);
  gui->add_option("--screenshot", viewer.screenshot,
                  "With --frames: save the window as this PNG before exiting");
  gui->add_option("--screenshot-scale", viewer.screenshotScale, "Screenshot size in window sizes: 1, 2 or 4")
      ->check(CLI::IsMember({1, 2, 4}));
  gui->add_flag("!--no-panels", viewer.screenshotPanels, "Screenshot of the mesh view alone");
  gui->add_flag("--play", viewer.play, "Start the optimiser at once");
  gui->add_option("--per-frame", viewer.perFrame,
                  "Iterations per displayed frame while playing (0: as fast as possible; the panel has the "
                  "same control)")
      ->check(CLI::Range(0, 20));
  gui->add_option("--energy", viewer.energy,
                  "Optimiser energy at start: hyperbolic | odt | cvt (the panel can "
                  "change it)")
      ->capture_default_str()
      ->check(CLI::IsMember({"hyperbolic", "odt", "cvt"}));
  gui->add_option("--split", viewer.split,
                  "Split view: this energy's run (hyperbolic | odt | cvt) on the same scene beside the "
                  "--energy one, both driven together (D toggles it)")
      ->check(CLI::IsMember({"hyperbolic", "odt", "cvt"}));
  gui->add_option("--scheme", viewer.scheme,
                  "Optimiser scheme at start: fast | thesis (the panel can change it)")
      ->capture_default_str()
      ->check(CLI::IsMember({"fast", "thesis"}));
  gui->add_option("--step", viewer.step,
                  "Thesis: step ε in mesh units (default 1e-3). Fast: first trial step as a fraction of the "
                  "local edge length (default 0.1)")
      ->check(stepNumber());
  gui->add_flag("--step-schedule", viewer.stepSchedule,
                "Thesis scheme: halve eps after a sweep without a new highest energy; stop at 1/1024 of it");
  gui->add_option("--size", windowSize, "Window size WIDTHxHEIGHT")->capture_default_str();

  auto* tri = app.add_subcommand("triangulate", "Delaunay mesh of the scene's points");
  addSceneOptions(*tri, scene);
  tri->add_option("--out", out, "Output mesh: .off .obj .ply .msh (2D); .mesh .ele (+.node) .msh .vtk (3D)")
      ->required();
  addMshOptions(*tri, msh);

  FigureOptions fig;
  std::string figEnergy = "all";
  auto* figures = app.add_subcommand(
      "figures",
      "The figure set of a scene: each energy's run as SVG plots and histograms, CSV and mesh pictures");
  addSceneOptions(*figures, scene);
  figures->add_option("--out", out, "Output directory")->required();
  figures->add_option("--energy", figEnergy, "hyperbolic | odt | cvt | all (the three side by side)")
      ->capture_default_str()
      ->check(CLI::IsMember({"hyperbolic", "odt", "cvt", "all"}));
  figures->add_option("--iters", fig.iters, "Maximum number of iterations of each run")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  figures->add_flag("!--no-pictures", fig.pictures, "No PNG pictures of the meshes (SVG and CSV only)");

  auto* optimize =
      app.add_subcommand("optimize", "Run the optimiser headless and write results to a directory");
  addSceneOptions(*optimize, scene);
  optimize->add_option("--out", out, "Output directory")->required();
  optimize->add_option("--energy", opt.energy, "hyperbolic | odt | cvt")
      ->capture_default_str()
      ->check(CLI::IsMember({"hyperbolic", "odt", "cvt"}));
  optimize->add_option("--scheme", opt.scheme, "fast | thesis")
      ->capture_default_str()
      ->check(CLI::IsMember({"fast", "thesis"}));
  optimize
      ->add_option("--step", opt.step,
                   "Thesis: step ε in mesh units (default 1e-3). Fast: first trial step as a fraction of the "
                   "local edge length (default 0.1)")
      ->check(stepNumber());
  optimize->add_flag("--allow-worse", opt.allowWorse,
                     "Fast scheme: the pure ascent, which may leave the worst element worse than the input's "
                     "(by default no iteration does)");
  optimize->add_flag(
      "--step-schedule", opt.stepSchedule,
      "Thesis scheme: halve eps after a sweep without a new highest energy; stop at 1/1024 of it");
  optimize
      ->add_option("--restarts", opt.restarts,
                   "After convergence: K times perturb the interior vertices (seeded by --seed), ascend "
                   "again, keep the mesh of highest energy")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  optimize->add_flag("--escape", opt.escape,
                     "3D: after the ascent, move the vertices of tets with a dihedral angle below 10° "
                     "where that raises the energy and removes slivers (sliver escape)");
  optimize->add_flag(
      "--polish", opt.polish,
      "3D: after everything else, flips and vertex moves chosen by the worst tets' "
      "dihedral angles; the mesh is then no longer Delaunay (said on stderr and in stats.json)");
  optimize->add_flag("--refine-hull", opt.refineHull,
                     "2D point cloud: before the ascent, move interior vertices onto the convex hull's long "
                     "edges, about one mesh edge apart (same vertex count, same hull), so that the triangles "
                     "on the hull can be well shaped");
  optimize->add_flag("--best", opt.best,
                     "The best worst element vdt makes from these vertices today: 2D --restarts 3 --polish "
                     "--refine-hull, 3D --escape --polish, both --boundary slide with the fast scheme "
                     "(restarts raise a 3D mesh's energy but not its worst tet; see the README)");
  optimize->add_option("--iters", opt.iters, "Maximum number of iterations per run")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  optimize->add_option("--tol", opt.tol, "Stop when the relative energy change falls below this")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  optimize->add_option("--threads", opt.threads, "Worker threads (0: all cores)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  optimize->add_option("--boundary", opt.boundary, "fixed | slide")
      ->capture_default_str()
      ->check(CLI::IsMember({"fixed", "slide"}));
  optimize
      ->add_option(
          "--format", opt.format,
          "Mesh format of before.* and after.*: off | obj | ply | msh (2D, default off); mesh | ele | "
          "vtk | msh (3D, default mesh)")
      ->check(CLI::IsMember({"off", "obj", "ply", "mesh", "ele", "vtk", "msh"}));
  addMshOptions(*optimize, msh);
  optimize->add_flag("--quiet", opt.quiet, "No progress lines on stderr");
  optimize->add_flag("!--no-pictures", opt.pictures, "Skip before.png and after.png");
  optimize->add_flag("--check", opt.check,
                     "Validate the mesh exactly after every iteration (slow; for debugging)");

  auto* eval = app.add_subcommand("eval", "Energy and quality of a mesh as it is, JSON on stdout");
  eval->add_option("FILE", file, "Mesh (.off .obj .ply; .mesh .ele; .msh) or point file")->required();

  auto* render =
      app.add_subcommand("render", "Offscreen picture of a mesh, point file or scene (no display needed)");
  std::string size = "1280x800";
  PictureOptions picture;
  render->add_option("FILE", file,
                     "Mesh (.off .obj .ply; .mesh .ele; .msh: drawn as it is) or point file (triangulated)");
  addSceneOptions(*render, scene);
  render->add_option("--out", out, "Output picture (.png)")->required();
  render->add_option("--size", size, "Picture size WIDTHxHEIGHT")->capture_default_str();
  render
      ->add_option(
          "--color-by", picture.colorBy,
          "2D: energy-ratio | min-angle | radius-ratio; 3D: min-dihedral | energy-ratio | radius-ratio "
          "(default: energy-ratio in 2D, min-dihedral in 3D)")
      ->check(CLI::IsMember({"energy-ratio", "min-angle", "radius-ratio", "min-dihedral"}));
  render->add_option("--title", picture.title, "Title line (default: the input's name)");

  // `vdt [gui] [SCENE]` (SPEC §3): options without a subcommand are the
  // visualiser's, so `vdt --random 2000 --dim 3` opens the window. Help stays
  // the whole program's.
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args[0].starts_with("-") && args[0] != "-h" && args[0] != "--help")
    args.insert(args.begin(), "gui");
  std::reverse(args.begin(), args.end()); // CLI11 takes the arguments last-first
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e); // prints help or the error
    return code == 0 ? 0 : 2;
  }

  try {
    if (*optimize || *gui)
      checkStep(*optimize ? opt.scheme : viewer.scheme, *optimize ? opt.step : viewer.step);
    if (*tri)
      return runTriangulate(scene, out, msh.options());
    if (*optimize) {
      opt.msh = msh.options();
      if (opt.best) {
        // What measured best for the worst element (README, restarts and
        // sliver escape, polish): restarts in 2D, the escape in 3D, the polish
        // and the boundary slide in both.
        const bool threeD = sceneDimension(scene) == 3;
        if (threeD) {
          opt.escape = true;
        } else {
          opt.restarts = std::max(opt.restarts, 3);
          opt.refineHull = true; // a point cloud's; a mesh's boundary is its own
        }
        opt.polish = true;
        const bool slide = opt.scheme == "fast" && opt.energy == "hyperbolic";
        if (slide)
          opt.boundary = "slide";
        if (!opt.quiet)
          std::cerr << "note: --best: "
                    << (threeD ? "--escape --polish"
                               : "--restarts " + std::to_string(opt.restarts) + " --polish --refine-hull")
                    << (slide ? " --boundary slide" : "") << "\n";
      }
      return runOptimize2(scene, opt, out);
    }
    if (*eval)
      return runEval(file);
    if (*figures) {
      if (figEnergy != "all")
        fig.energies = {figEnergy};
      return runFigures(scene, fig, out);
    }
    if (*render) {
      parseSize(size, picture.width, picture.height);
      return runRender(scene, file, picture, out);
    }
    // `vdt` alone, or `vdt gui`: the visualiser.
    if (!viewer.screenshot.empty() && viewer.frames == 0 && viewer.untilIteration < 0)
      throw InputError("--screenshot needs --frames N or --until-iteration K (what to save)");
    parseSize(windowSize, viewer.width, viewer.height);
    checkScreenshotSize(viewer);
    viewer.scene = scene;
    return runViewer(viewer);
  } catch (const InputError& e) {
    std::cerr << "vdt: error: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "vdt: error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "vdt: internal error: " << e.what() << "\n";
    return 1;
  }
}

} // namespace

int runCli(int argc, char** argv) {
  removeTemporariesOnSignal(); // before any command writes a file
  std::unique_ptr<tbb::global_control> threads;
  try {
    threads = threadLimitFromEnvironment(); // VDT_TBB_THREADS, for the whole run
  } catch (const InputError& e) {
    std::cerr << "vdt: error: " << e.what() << "\n";
    return 2;
  }
  return checkedStdout(runCommand(argc, argv));
}

} // namespace vdt
