#pragma once
// 3D Delaunay tetrahedralisation, two constructions that must give the same
// tets (the perturbed Delaunay tetrahedralisation is unique, see
// predicates_sos.h):
//  - incremental (default): Bowyer–Watson insertion in BRIO + Hilbert order,
//    each point located by a visibility walk from the previous insertion;
//  - quickhull: the thesis' Algorithm 1 on the points lifted to the paraboloid
//    (delaunay3_quickhull.h).
#include "core/tet/tet_complex.h"

#include <cstdint>
#include <span>
#include <vector>

namespace vdt {

struct Delaunay3Stats {
  std::size_t inputPoints = 0;
  std::size_t duplicates = 0;     // points merged into an earlier identical one
  std::size_t walkSteps = 0;      // tets visited by point location
  std::size_t cavityTets = 0;     // tets removed by insertions, in total
  std::size_t degenerateTies = 0; // conflict tests decided by the perturbation (finite and ghost)
};

struct Delaunay3Result {
  // Vertex v of the complex is the v-th distinct input point, in order of
  // first occurrence.
  TetComplex mesh;
  // For each input point, the vertex that represents it (duplicates share
  // the vertex of their first occurrence).
  std::vector<VertexId> vertexOfInput;
  Delaunay3Stats stats;
};

enum class Delaunay3Method { Incremental, QuickHull };

// The Delaunay tetrahedralisation of the points, closed by ghost tets, hull
// vertices marked on the hull and fixed. Exact predicates with the symbolic perturbation
// of predicates_sos.h: no flat tet ever, grids and cospherical sets included.
// Throws InputError for fewer than 4 distinct points or all points coplanar.
Delaunay3Result delaunay3(std::span<const glm::dvec3> points,
                          Delaunay3Method method = Delaunay3Method::Incremental, std::uint64_t seed = 0x5eed);

// --- Pieces for other algorithms (vertex relocation, repair) ---------------

// A tet of `mesh` (finite, or the ghost whose face q sees from outside the
// hull) that contains q, found by a visibility walk from `hint`.
TetId locatePoint(const TetComplex& mesh, const glm::dvec3& q, TetId hint, std::size_t* steps = nullptr);

// Inserts vertex v (a point of the mesh, vertexTet(v) == kNoTet) into the
// Delaunay complex by Bowyer–Watson: the cavity of tets in conflict with it
// is replaced by its star. Returns a tet incident to v, or kNoTet (complex
// unchanged) when the point coincides with an existing vertex. Keeps the
// on-hull flags current; the fixed flags are the caller's (a vertex that
// joins or leaves the hull keeps its own). `hint` is a starting tet for the
// walk.
TetId insertVertex(TetComplex& mesh, VertexId v, TetId hint);

} // namespace vdt
