#pragma once
// Structural and geometric validity of a finite 2D Delaunay triangulation,
// for tests and debug runs. Everything is decided exactly.
#include "core/base/validation.h"
#include "core/tri/mesh2.h"

namespace vdt {

// Checks: at least one triangle; half-edge consistency (opposite/next/prev/
// face links, triangles); no isolated vertex; every triangle positively
// oriented (exact orient2d, counted in notPositive); when requireConvexHull,
// one boundary loop whose vertices are exactly the points on the convex hull
// of all vertices (collinear hull points included), else (a domain: an outer
// boundary and holes) one loop or more; the Euler characteristic of a disk
// with that many holes; with requireConvexHull, that loop convex and turning
// once (so the positive triangles cover the hull exactly once, decided
// without an area sum), else the triangles covering one point (inside the
// first triangle) exactly once; and, when
// requireDelaunay, every interior edge that is not a constraint (an OpenMesh
// feature edge) locally Delaunay (exact incircle <= 0, counted in
// notDelaunay): the mesh is then constrained Delaunay.
Validation validate2(const Mesh2& mesh, const ValidateOptions& options = {});

} // namespace vdt
