#include "core/tri/delaunay2.h"

#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/points/merge_duplicates.h"
#include "core/points/spatial_sort.h"
#include "core/tri/mesh2_from_triangulation.h"
#include "core/tri/triangulation2.h"

#include <cmath>
#include <string>

namespace vdt {

using predicates::orient2d;

Delaunay2Result delaunay2(std::span<const glm::dvec2> input, std::uint64_t seed) {
  Delaunay2Result result;
  Delaunay2Stats& stats = result.stats;
  stats.inputPoints = input.size();
  for (std::size_t i = 0; i < input.size(); ++i)
    if (!std::isfinite(input[i].x) || !std::isfinite(input[i].y))
      throw InputError("point " + std::to_string(i + 1) + " has a coordinate that is not a finite number");

  MergedPoints<glm::dvec2> merged = mergeDuplicates(input);
  stats.duplicates = merged.duplicates;
  result.vertexOfInput = std::move(merged.indexOf);
  const std::vector<glm::dvec2> pts = std::move(merged.points);
  if (pts.size() < 3)
    throw InputError("need at least 3 distinct points to triangulate, got " + std::to_string(pts.size()));

  std::vector<std::uint32_t> order = brioHilbertOrder2(pts, seed);
  // The first triangle: the first point, the next, and the first point not
  // collinear with them. The collinear ones skipped are inserted later.
  const glm::dvec2 &a = pts[order[0]], &b = pts[order[1]];
  if (!bringForward(order, 2, [&](std::uint32_t i) { return orient2d(a, b, pts[i]) != 0; }))
    throw InputError("all " + std::to_string(pts.size()) + " distinct points are collinear");

  // Built on flat arrays, then the half-edge mesh filled once; the ghost
  // triangles around the vertex at infinity are left out, which leaves the
  // triangulated convex hull, its boundary vertices the hull's.
  const Triangulation2 tri = triangulate2(pts, order, stats);
  result.mesh = meshFromTriangulation(tri, pts);
  return result;
}

} // namespace vdt
