#pragma once
// What a run on a domain must keep: the boundary facets (edges in 2D,
// triangles in 3D: the outer boundary, holes and cavities, and the
// constraints inside: 2D constrained edges, 3D interfaces), each by its
// vertices' coordinates, and the area or volume the mesh covers. Two shapes
// compare equal only when every facet is there with bit-identical
// coordinates; `vdt optimize` reports the comparison in stats.json.
#include "core/tet/tet_mesh.h"
#include "core/tri/mesh2.h"

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace vdt {

struct BoundaryShape {
  // One entry per facet: its vertices' coordinates, the vertices in
  // lexicographic order; the entries sorted. Orientation is not recorded
  // (the simplices' positive orientation already fixes it).
  std::vector<std::vector<double>> facets;
  double measure = 0.0; // Σ simplex areas (2D) or volumes (3D)
  // (tag, Σ volumes) per region, by tag, for a mesh with regions (3D).
  std::vector<std::pair<std::int32_t, double>> regions;
};

BoundaryShape boundaryShape(const Mesh2& mesh);
// The faces of exactly one tet, and with regions the interfaces (faces
// between tets of two regions); tets in vdt's orientation (orient3d > 0).
BoundaryShape boundaryShape(const TetMesh& mesh);

// |after - before| / before of the measures (0 when both are 0).
double measureChange(const BoundaryShape& before, const BoundaryShape& after);

} // namespace vdt
