#pragma once
// The full invariant check of a tetrahedral complex, for tests, `--check`
// runs and debug builds. Exact predicates throughout.
#include "core/tet/tet_complex.h"

#include <string>
#include <vector>

namespace vdt {

struct Validation3 {
  bool ok = true;
  std::vector<std::string> problems; // the first few, human-readable
};

struct Validate3Options {
  bool requireDelaunay = true;   // every interior face locally Delaunay (insphereSoS < 0)
  bool requireConvexHull = true; // every hull edge convex (ghost faces)
};

// Checks: live tets reference live neighbours and valid vertices; adjacency
// is symmetric and neighbours share exactly the face's three vertices; every
// finite tet is strictly positive (orient3d > 0); each face is in exactly two
// tets; vertexTet points at a live tet containing the vertex; every ghost
// has exactly one infinite vertex and a finite neighbour on its finite face;
// the hull is convex; on-hull flags equal the hull vertices; the finite tet
// volumes sum to the hull volume (relative 1e-9, a floating sanity check);
// Euler characteristic V − E + F − T = 1 of the finite complex; and, when
// asked, every interior face is locally Delaunay under the perturbation.
Validation3 validate3(const TetComplex& mesh, const Validate3Options& options = {});

} // namespace vdt
