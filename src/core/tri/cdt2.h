#pragma once
// The exact constrained Delaunay triangulation (CDT) of a planar
// straight-line graph (pslg.h), restricted to its domain as Triangle's
// `-p` does: the Delaunay triangulation of the points, each segment recovered
// by flipping the edges it crosses, the triangles outside the outer boundary
// or in a hole removed, then Lawson flips that never flip a segment.
#include "core/tri/mesh2.h"
#include "core/tri/pslg.h"

#include <cstdint>
#include <limits>
#include <vector>

namespace vdt {

struct Cdt2Stats {
  std::size_t inputPoints = 0;
  std::size_t duplicatePoints = 0; // points merged into an earlier identical one
  std::size_t inputSegments = 0;
  std::size_t duplicateSegments = 0; // segments joining the same two points as an earlier one, dropped
  std::size_t constrainedEdges = 0;  // mesh edges marked constrained (segments split at collinear points)
  std::size_t recoveryFlips = 0;     // flips that removed the edges crossing segments
  std::size_t removedTriangles = 0;  // outside the outer boundary or in a hole
  std::size_t removedVertices = 0;   // left without a triangle (points outside the domain)
  std::size_t holesOutsideHull = 0;  // hole points outside the convex hull: nothing to remove
  std::size_t lawsonFlips = 0;       // flips from the recovered triangulation to the CDT
};

struct Cdt2Result {
  // The CDT: every triangle positively oriented, segments marked constrained
  // (constraints2.h), boundary loops made of segments only.
  Mesh2 mesh;
  // For each input point, its mesh vertex, or kNoVertex for a point outside
  // the domain. Removing those renumbers the others (OpenMesh's garbage
  // collection moves the last vertices into the gaps), so the mesh's vertex
  // order is not the input's when a point was removed.
  static constexpr std::uint32_t kNoVertex = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> vertexOfInput;
  Cdt2Stats stats;
};

// Decided by exact predicates throughout; cocircular ties are broken by the
// symbolic perturbation of predicates_sos2.h, so the result depends on the
// PSLG's geometry alone: the same triangles for every order of its points and
// segments. Rules: points equal in both coordinates are one vertex; a segment
// through another point is split there; a repeated segment counts once.
// Throws InputError for: fewer than 3 distinct points or all collinear; a
// segment index out of range; a segment whose two ends are the same point;
// two segments that cross at a point that is not one of the points (no
// Steiner points are added), naming both; a hole point on a segment; and a
// domain with no triangle (e.g. an outer boundary that is not closed).
Cdt2Result constrainedDelaunay2(const Pslg& pslg);

} // namespace vdt
