#pragma once
// The headless subcommands. Each returns the process exit code and throws
// InputError for bad input (the CLI maps it to exit 2).
#include "app/cli/picture.h"
#include "app/cli/scene_input.h"
#include "core/io/msh_options.h"

#include <filesystem>
#include <string>
#include <vector>

namespace vdt {

struct OptimizeOptions {
  std::string energy = "hyperbolic";
  std::string scheme = "fast";
  double step = 0.0;         // 0: the scheme's default
  bool stepSchedule = false; // thesis: halve ε when the energy stalls
  bool allowWorse = false;   // fast: drop the never-worse rule (the pure method)
  int restarts = 0;          // perturb and ascend again K times, keep the best (restarts.h)
  bool escape = false;       // 3D: sliver escape after the ascent (optimizer3.h)
  bool polish = false;       // a last pass that gives up Delaunay for the worst elements (polish3.h)
  bool refineHull = false;   // 2D point cloud: interior vertices onto long hull edges first (hull_refine2.h)
  bool best = false;         // --best: what improves the worst element most (cli.cpp)
  int iters = 1000;
  double tol = 1e-10;
  int threads = 0;
  std::string boundary = "fixed";
  std::string format; // empty: off (2D), mesh (3D)
  bool quiet = false;
  bool check = false;   // validate the mesh (exactly) after every iteration
  bool pictures = true; // before.png and after.png
  MshOptions msh;       // how before.msh and after.msh are written
};

int runOptimize3(const SceneOptions& scene, const OptimizeOptions& opts, const std::string& outDir);

int runTriangulate(const SceneOptions& scene, const std::string& out, const MshOptions& msh);
int runOptimize2(const SceneOptions& scene, const OptimizeOptions& opts, const std::string& outDir);
int runEval(const std::string& file);

// vdt figures: each energy's run of the scene, as figures (cmd_figures.cpp).
struct FigureOptions {
  std::vector<std::string> energies{"hyperbolic", "odt", "cvt"};
  int iters = 300;
  bool pictures = true; // the meshes as PNG too (needs OSMesa)
  int threads = 0;
};
int runFigures(const SceneOptions& scene, const FigureOptions& options, const std::string& outDir);
int runRender(const SceneOptions& scene, const std::string& file, const PictureOptions& picture,
              const std::string& out);

} // namespace vdt
