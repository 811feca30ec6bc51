#pragma once
// The full invariant check of a tetrahedral complex, for tests, `--check`
// runs and debug builds. Exact predicates throughout.
#include "core/base/validation.h"
#include "core/tet/tet_complex.h"

namespace vdt {

// Checks: live tets reference live neighbours and valid vertices; adjacency
// is symmetric and neighbours share exactly the face's three vertices; every
// finite tet is strictly positive (orient3d > 0); each face is in exactly two
// tets; vertexTet points at a live tet containing the vertex; every ghost
// has exactly one infinite vertex and a finite neighbour on its finite face;
// the hull is convex (requireConvexHull); on-hull flags equal the hull
// vertices; the finite tets cover one point (inside the first finite tet)
// exactly once, counted with orient3d, so the hull surface does not wind
// twice (no floating volume sum: it cannot see that, see checkCoverage);
// Euler characteristic
// V − E + F − T of the finite complex 1 (requireConvexHull) or half the
// boundary surface's V − E + F (a domain: 0 for a solid torus, 2 with a
// cavity); and, when requireDelaunay, every
// interior face is locally Delaunay under the perturbation (insphereSoS < 0,
// counted in notDelaunay) and so is each hull face among its coplanar
// neighbours (not for a domain's complex, TetComplex::isDomain, whose
// boundary is a constraint). Flat or inverted finite tets are counted in
// notPositive.
Validation validate3(const TetComplex& mesh, const ValidateOptions& options = {});

} // namespace vdt
