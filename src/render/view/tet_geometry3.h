#pragma once
// The triangles that show a tetrahedral mesh, built on the CPU (no GL): which
// tets are visible (a cut-away slice, a quality filter), which of their faces
// can be seen, each face shrunk towards its tet's centroid and given its
// tet's outward normal and value. The renderer uploads the result as is.
//
// The cut-away view is the one of TetGen's and Gmsh's viewers and
// Polyscope's slice planes: whole tets are removed (never cut), so the cut
// surface shows the mesh's real elements; shrinking separates the tets so
// that each one reads as a solid of its own.
#include "core/tet/tet_mesh.h"
#include "render/view/view3.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace vdt::render {

// Keeps the tets whose centroid c satisfies dot(normal, c) <= offset: the
// normal points into the half that is cut away.
struct SlicePlane {
  bool enabled = true;
  glm::dvec3 normal{1.0, 0.0, 0.0};
  // Where the plane lies along the normal, as a fraction of the mesh's
  // extent in that direction: 0 at the box's lowest point (nothing kept),
  // 0.5 through its centre, 1 at its highest (everything kept).
  double position = 0.5;

  bool operator==(const SlicePlane&) const = default;
};

// The plane's offset (dot(normal, x) = offset on it) for a mesh with these
// bounds; the normal need not be unit length.
double sliceOffset(const SlicePlane& slice, const Box3& bounds);

// Shows only the tets whose value is worse than a threshold: below it
// (quantities where small is bad, like the minimum dihedral angle) or above
// it. A tet without a value (NaN) counts as worse.
struct ValueFilter {
  bool enabled = false;
  double threshold = 20.0;
  bool showBelow = true;

  bool operator==(const ValueFilter&) const = default;
};

struct TetGeometryOptions {
  // 1: tets at full size; 0.9 leaves gaps of 10% between neighbours.
  double shrink = 0.9;
  SlicePlane slice;
  ValueFilter filter;

  bool operator==(const TetGeometryOptions&) const = default;
};

// One vertex of a drawn triangle. Every triangle has its own three vertices
// (flat normals, shrunk faces are not shared), consecutive in the list and
// counter-clockwise seen from outside the tet: the drawn faces bound closed
// solids, so back faces can be culled.
struct TetVertex3 {
  float position[3]; // mesh units relative to TetGeometry3::origin (precision far from 0)
  float normal[3];   // the face's unit normal, out of its tet
  float value;       // the tet's value; kNoValue when it has none
};
// Stands for NaN in TetVertex3::value: GPUs may drop NaN in varyings.
inline constexpr float kNoValue = 3.0e38f;

// The face neighbours (tet_mesh.h) of a mesh from anywhere, by matching
// faces: a face of more than two tets is left open, so a broken mesh still
// draws. Computed once per connectivity; meshes that come from a TetComplex
// have them already (TetComplex::finiteNeighbours). Throws
// std::invalid_argument for a tet naming a vertex that does not exist.
TetNeighbours tetNeighbours(const TetMesh& mesh);
// Throws std::invalid_argument for a tet naming a vertex that does not exist.
void checkTetIndices(const TetMesh& mesh);

// Which tets pass the slice and the filter (1) or are hidden (0). values may
// be shorter than the tets (missing ones are NaN).
std::vector<std::uint8_t> visibleTets(const TetMesh& mesh, std::span<const double> values,
                                      const TetGeometryOptions& options, const Box3& bounds);

struct TetGeometry3 {
  glm::dvec3 origin{0.0};
  std::vector<TetVertex3> vertices; // 3 per triangle
  std::size_t visibleTetCount = 0;

  std::size_t triangleCount() const { return vertices.size() / 3; }
};

// The triangles to draw. Unshrunk (shrink >= 1), a face shared by two
// visible tets cannot be seen and is left out: with nothing hidden only the
// boundary remains, with a slice the boundary and the cut surface. Shrunk,
// every face of every visible tet can be seen through the gaps. neighbours
// must be tetNeighbours(mesh); bounds those of mesh.points.
TetGeometry3 buildTetGeometry(const TetMesh& mesh, std::span<const double> values,
                              const TetNeighbours& neighbours, const TetGeometryOptions& options,
                              const Box3& bounds);

} // namespace vdt::render
