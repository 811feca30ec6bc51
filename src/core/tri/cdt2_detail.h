#pragma once
// The stages of constrainedDelaunay2 (cdt2.h), each in its own file.
#include "core/tri/cdt2.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace vdt::cdt2 {

// A segment between two mesh vertices, and the input segment it comes from
// (for messages naming the segments that cross).
struct VertexSegment {
  std::array<std::uint32_t, 2> ends;
  std::size_t input;
};

// Makes every segment a chain of edges of the triangulation of the convex
// hull `mesh` (no vertex at infinity), split at the vertices exactly on it,
// each edge marked constrained. Throws InputError when a segment crosses one
// recovered before it. Returns the flips made.
std::size_t recoverSegments(Mesh2& mesh, std::span<const VertexSegment> segments, const Pslg& pslg);

struct Carving {
  std::size_t triangles = 0;
  std::size_t vertices = 0;
  std::size_t holesOutsideHull = 0;
};

// Removes the triangles outside the domain, as Triangle does: "outside"
// spreads across unconstrained edges from the triangles on a convex hull edge
// that is not a segment and from those containing a hole point. Vertices left
// without a triangle go too, and the mesh is garbage-collected: `vertexOf`
// (mesh vertex of each input point) is renumbered to match, kNoVertex for the
// removed ones.
Carving carveDomain(Mesh2& mesh, const Pslg& pslg, std::vector<std::uint32_t>& vertexOf);

// Lawson flips of the unconstrained edges that are not locally Delaunay under
// the perturbed incircle test (predicates_sos2.h), to the unique CDT.
std::size_t flipToCdt(Mesh2& mesh);

// "segment 7 (line 20: points 4 and 5)" in the file's numbering.
std::string describeSegment(const Pslg& pslg, std::size_t k);

} // namespace vdt::cdt2
