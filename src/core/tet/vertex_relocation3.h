#pragma once
// Delaunay-preserving vertex removal and relocation: the repair path that
// always succeeds, from a Delaunay complex, where Lawson flips can get stuck
// (move vertices one at a time with relocateVertex instead of moving them
// all and flipping).
//
// Removal (Devillers & Teillaud): the hole left by the star of v is filled
// with the tets of the Delaunay tetrahedralisation of v's link vertices whose
// circumsphere contains v, so the result is exactly the Delaunay
// tetrahedralisation without v, under the same perturbation. Hull vertices
// are not removed: removing one would change the hull.
#include "core/tet/tet_complex.h"

#include <glm/vec3.hpp>

namespace vdt {

// Removes interior vertex v from a Delaunay complex; vertexTet(v) becomes
// kNoTet (its point stays). Returns false (complex unchanged) for
// a hull vertex, a vertex not in the complex, or when the fill does not
// match the hole (checked before any change; happens only when the complex
// was not Delaunay around v).
bool removeVertex(TetComplex& mesh, VertexId v);

// Moves interior vertex v of a Delaunay complex to `to` keeping it Delaunay:
// remove v, set its point, insert it again. The result is the Delaunay
// tetrahedralisation of the moved points (unique under the perturbation).
// Returns false (complex unchanged, point not moved) when v is a hull
// vertex, when `to` coincides with another vertex, lies on the hull (v would
// become a hull vertex) or outside it, or is not finite. `to` equal to v's
// own point is a successful no-op.
bool relocateVertex(TetComplex& mesh, VertexId v, const glm::dvec3& to);

} // namespace vdt
