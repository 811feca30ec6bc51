#pragma once
// Constrained edges of a 2D mesh: the segments of a PSLG, which flips never
// cross (flips2.h) and whose vertices the optimiser never moves. They are
// marked with OpenMesh's edge status "feature" flag, which flips keep on the
// edge (a constrained edge is never flipped) and garbage collection carries.
#include "core/tri/mesh2.h"

namespace vdt {

inline bool isConstrained(const Mesh2& mesh, Mesh2::EdgeHandle e) {
  return mesh.status(e).feature();
}

inline void setConstrained(Mesh2& mesh, Mesh2::EdgeHandle e, bool constrained = true) {
  mesh.status(e).set_feature(constrained);
}

// A vertex the optimiser keeps in place: on the boundary (outer or a hole's),
// or on an interior constrained edge, which moving it would bend.
inline bool isFixedVertex(const Mesh2& mesh, Mesh2::VertexHandle v) {
  if (mesh.is_boundary(v))
    return true;
  for (auto e : mesh.ve_range(v))
    if (isConstrained(mesh, e))
      return true;
  return false;
}

} // namespace vdt
