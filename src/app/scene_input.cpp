#include "scene_input.h"

#include "core/errors.h"
#include "core/mesh_io2d.h"
#include "core/point_io.h"
#include "core/scenes.h"

#include <CLI/CLI.hpp>
#include <iostream>

namespace vdt {

void addSceneOptions(CLI::App& cmd, SceneOptions& opts) {
  auto* in = cmd.add_option("--in", opts.in, "Point file (.xyz .txt .node) or 2D mesh (.off .obj .ply)");
  auto* random =
      cmd.add_option("--random", opts.random, "Generate N random points instead of reading a file");
  in->excludes(random);
  cmd.add_option("--dim", opts.dim, "Dimension, 2 or 3 (default: follows the input)")
      ->check(CLI::IsMember({2, 3}));
  cmd.add_option("--domain", opts.domain, "disk, disk-ring, square (2D); cube, cube-shell (3D)")
      ->check(CLI::IsMember({"disk", "disk-ring", "square", "cube", "cube-shell"}));
  cmd.add_option("--seed", opts.seed, "Random seed of the scene")->capture_default_str();
}

namespace {

[[noreturn]] void threeD() {
  throw NotImplementedError(
      "3D input: the tetrahedral pipeline is not in this build yet; only 2D is supported");
}

} // namespace

SceneMesh loadScene(const SceneOptions& opts) {
  if (opts.in.empty() && opts.random == 0)
    throw InputError("no scene: give --in FILE or --random N");
  std::vector<glm::dvec2> pts;
  SceneMesh out;
  if (!opts.in.empty()) {
    if (isMesh2Path(opts.in)) {
      const Mesh2 m = readMesh2(opts.in);
      for (auto v : m.vertices())
        pts.push_back(pos2(m, v));
    } else {
      const PointSet ps = readPoints(opts.in);
      if (ps.dim == 3 || opts.dim == 3)
        threeD();
      for (const auto& p : ps.points)
        pts.emplace_back(p.x, p.y);
    }
    out.description = opts.in;
  } else {
    const int dim = opts.dim != 0 ? opts.dim : (opts.domain.empty() ? 2 : sceneDimension(opts.domain));
    if (dim == 3)
      threeD();
    SceneSpec spec{opts.domain.empty() ? "disk" : opts.domain, opts.random, opts.seed};
    if (sceneDimension(spec.domain) != 2)
      throw InputError("domain '" + spec.domain + "' is 3D but --dim 2 was given");
    for (const auto& p : makeScene(spec))
      pts.emplace_back(p.x, p.y);
    out.description =
        spec.domain + ", " + std::to_string(spec.n) + " points, seed " + std::to_string(spec.seed);
  }
  Delaunay2Result dt = [&] {
    try {
      return delaunay2d(pts);
    } catch (const InputError& e) {
      throw InputError(out.description + ": " + e.what());
    }
  }();
  if (dt.stats.duplicates > 0)
    std::cerr << "warning: " << out.description << ": merged " << dt.stats.duplicates << " duplicate point"
              << (dt.stats.duplicates == 1 ? "" : "s") << "\n";
  out.mesh = std::move(dt.mesh);
  out.inputPoints = dt.stats.inputPoints;
  out.duplicates = dt.stats.duplicates;
  return out;
}

} // namespace vdt
