#pragma once
// SCENE on the command line: `--in FILE` or `--random N [--dim 2|3]
// [--domain NAME] [--seed S]`, resolved to a 2D or 3D Delaunay mesh.
#include "core/tet/delaunay3.h"
#include "core/tri/delaunay2.h"

#include <cstdint>
#include <span>
#include <string>

namespace CLI {
class App;
}

namespace vdt {

// The largest --random: ten million points already take gigabytes in 3D;
// more is refused up front rather than failing in an allocation later.
inline constexpr std::size_t kMaxRandomPoints = 10'000'000;

struct SceneOptions {
  std::string in; // point or mesh file
  std::size_t random = 0;
  int dim = 0;        // 0: follow the input
  std::string domain; // empty: disk (2D) or cube (3D)
  std::uint64_t seed = 1;
  std::string delaunay = "incremental"; // 3D construction: incremental | quickhull
  // A mesh file: triangulate its points (Delaunay, convex hull) instead of
  // taking the mesh as it is.
  bool retriangulate = false;
};

// Adds the SCENE options to a subcommand.
void addSceneOptions(CLI::App& cmd, SceneOptions& opts);

struct SceneMesh2 {
  Mesh2 mesh;
  std::string description; // e.g. "disk-ring, 1000 points, seed 1" or the file name
  std::size_t inputPoints = 0;
  std::size_t duplicates = 0;
  // The file's own mesh, taken as it is: its boundary (outer boundary and
  // holes) is the domain's and need not be convex, and the mesh need not be
  // Delaunay until the first iteration's flips.
  bool domain = false;
  // The mesh's positions are the input's times 2^scaleExponent (see
  // normaliseScale); what is written for the user is scaled back.
  int scaleExponent = 0;
};

// The scene's dimension: --dim, else the domain's, else the file's (a 3D
// mesh file, or a point file with a nonzero z). Reads a point file to decide.
int sceneDimension(const SceneOptions& opts);

// The 2D mesh of the scene: a mesh file as it is (prepareInputMesh2; with
// --retriangulate, the Delaunay mesh of its points), else the Delaunay mesh
// of the points. Warns on stderr about merged duplicates and dropped unused
// vertices. Throws InputError for bad input or a 3D scene.
SceneMesh2 loadScene2(const SceneOptions& opts);

struct SceneMesh3 {
  TetComplex mesh;
  std::string description;
  std::size_t inputPoints = 0;
  std::size_t duplicates = 0;
  double seconds = 0.0; // construction time
  // The file's own mesh, taken as it is (mesh.isDomain()): its boundary
  // surface (outer surface and cavities) is kept and need not be convex.
  bool domain = false;
  // The file's physical groups (region, tagged triangles, names; points and
  // tets left empty), for the meshes written from it (tet_groups.h).
  TetMesh groups;
  // As SceneMesh2::scaleExponent.
  int scaleExponent = 0;
};

// The 3D mesh of the scene: a mesh file as it is (its tets become the
// complex, a domain whose boundary vertices are fixed; with
// --retriangulate, the Delaunay tetrahedralisation of its points), else the
// Delaunay tetrahedralisation of the points. Throws InputError for bad input
// (a mesh whose boundary is not a closed manifold surface, a face shared by
// three tets, a flat tet: the message names the file and the face or tet)
// and for a 2D scene. A mesh of several regions keeps the interfaces
// between them like its boundary (TetComplex::hasRegions).
SceneMesh3 loadScene3(const SceneOptions& opts);

// Extreme but finite coordinates (issue 13): a scene whose largest
// coordinate magnitude is outside [2^-100, 2^100] (exact_scale.h) is scaled
// by a power of two into that range as it is loaded, and scaled back where
// coordinates leave the program (mesh files, displacements, the thesis
// step). This is the narrowest place that covers every command and the
// window: every scene passes through loadScene2/3 (and eval and render of a
// mesh file through these functions), before any construction or energy;
// the energies, angles and pictures are scale-invariant, and exact
// predicates keep their signs, so nothing else needs to know. Files keep the
// user's coordinates bit for bit for every vertex that did not move.
// Returns the exponent; throws InputError "WHAT: ..." when no power of two
// scales every coordinate exactly (they span more than about 2^1100).
int normaliseScale(std::span<glm::dvec2> points, const std::string& what);
int normaliseScale(std::span<glm::dvec3> points, const std::string& what);
int normaliseScale(Mesh2& mesh, const std::string& what);
// `mesh` in the input's coordinates: itself when k is 0, else a copy in
// `storage`, scaled by 2^-k.
const Mesh2& inInputUnits(const Mesh2& mesh, int k, Mesh2& storage);
// Scales `mesh`'s points by 2^-k, back to the input's coordinates.
void toInputUnits(TetMesh& mesh, int k);

} // namespace vdt
