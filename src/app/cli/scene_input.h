#pragma once
// SCENE on the command line: `--in FILE` or `--random N [--dim 2|3]
// [--domain NAME] [--seed S]`, resolved to a 2D or 3D Delaunay mesh.
#include "core/tet/delaunay3.h"
#include "core/tri/delaunay2.h"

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
  std::string delaunay = "incremental"; // 3D construction: incremental | quickhull
};

// Adds the SCENE options to a subcommand.
void addSceneOptions(CLI::App& cmd, SceneOptions& opts);

struct SceneMesh2 {
  Mesh2 mesh;
  std::string description; // e.g. "disk-ring, 1000 points, seed 1" or the file name
  std::size_t inputPoints = 0;
  std::size_t duplicates = 0;
};

// The scene's dimension: --dim, else the domain's, else the file's (a 3D
// mesh file, or a point file with a nonzero z). Reads a point file to decide.
int sceneDimension(const SceneOptions& opts);

// Builds the 2D Delaunay mesh of the scene. Warns on stderr about merged
// duplicates. Throws InputError for bad input or a 3D scene.
SceneMesh2 loadScene2(const SceneOptions& opts);

struct SceneMesh3 {
  TetComplex mesh;
  std::string description;
  std::size_t inputPoints = 0;
  std::size_t duplicates = 0;
  double seconds = 0.0; // construction time
};

// Builds the 3D Delaunay tetrahedralisation of the scene (a mesh file's
// vertices are re-triangulated: the optimiser needs a Delaunay complex of a
// convex hull). Throws InputError for bad input or a 2D scene.
SceneMesh3 loadScene3(const SceneOptions& opts);

} // namespace vdt
