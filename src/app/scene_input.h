#pragma once
// SCENE on the command line: `--in FILE` or `--random N [--dim 2|3]
// [--domain NAME] [--seed S]`, resolved to a 2D Delaunay mesh.
#include "core/delaunay2d.h"

#include <cstdint>
#include <string>

namespace CLI {
class App;
}

namespace vdt {

struct SceneOptions {
  std::string in; // point or mesh file
  std::size_t random = 0;
  int dim = 0;        // 0: follow the input
  std::string domain; // empty: disk (2D) or cube (3D)
  std::uint64_t seed = 1;
};

// Adds the SCENE options to a subcommand.
void addSceneOptions(CLI::App& cmd, SceneOptions& opts);

struct SceneMesh {
  Mesh2 mesh;
  std::string description; // e.g. "disk-ring, 1000 points, seed 1" or the file name
  std::size_t inputPoints = 0;
  std::size_t duplicates = 0;
};

// Builds the Delaunay mesh of the scene. Warns on stderr about merged
// duplicates. Throws InputError for bad input, NotImplementedError for 3D.
SceneMesh loadScene(const SceneOptions& opts);

} // namespace vdt
