#pragma once
// --refine-hull (issue 12), for a 2D point cloud, whose domain is the convex
// hull of its points: the hull of random points has edges several times
// longer than the mesh's own (on `disk` 10^4 up to 11 times), and a
// triangle on such an edge cannot be well shaped while the edge's ends are
// its only boundary vertices, which stay fixed. Before the ascent, interior
// vertices are moved onto those edges, evenly, about one typical edge length
// apart (closer next to a short hull edge), so that the vertex count and the domain stay what they were.
//
// A point put on a segment of arbitrary slope is in general not
// representable, and one a rounding inside the segment would make a flat
// triangle. So the moved vertices lie exactly on their edge where rounding
// allows it (an axis-aligned edge), and otherwise just outside it, by at most
// 2^-32 of the edge's length along a parabola over it (the hull's area grows
// by under 10^-10 of a 1-by-1 domain's), and the new hull polygon is checked
// to be strictly convex at every new vertex with exact orient2d; an edge
// where that fails keeps its vertices. The mesh is then the Delaunay mesh of
// the moved points, each vertex keeping its index, checked to have the old
// hull vertices and the moved ones on its boundary (else nothing changes).
#include "core/tri/mesh2.h"

#include <cstddef>

namespace vdt {

struct HullRefineOptions2 {
  // Target spacing of the vertices along the hull, in multiples of the
  // median interior edge length: an edge of length L receives
  // round(L / spacing) - 1 vertices.
  double spacingFactor = 1.1;
  // Next to a short hull edge the spacing starts at that edge's length and
  // grows by this much per unit length along the hull.
  double grading = 0.5;
  // At most this fraction of the interior vertices moves to the hull.
  double maxFractionMoved = 0.25;
};

struct HullRefineReport2 {
  std::size_t edgesSplit = 0;    // hull edges that received vertices
  std::size_t verticesMoved = 0; // interior vertices now on the hull
  std::size_t edgesKept = 0;     // long edges left whole (convexity, no vertex near)
  double spacing = 0.0;          // target spacing along the hull, mesh units
};

// `mesh` must be the Delaunay mesh of a point cloud (boundary: the convex
// hull, no constrained edges).
HullRefineReport2 refineHull2(Mesh2& mesh, const HullRefineOptions2& options = {});

} // namespace vdt
