#include "core/tri/delaunay2.h"

#include "core/base/errors.h"
#include "core/base/thread_limit.h"
#include "core/exact/predicates.h"
#include "core/points/merge_duplicates.h"
#include "core/points/spatial_sort.h"
#include "core/tri/mesh2_from_triangulation.h"
#include "core/tri/triangulation2.h"

#include <tbb/task_group.h>

#include <chrono>
#include <cmath>
#include <string>

namespace vdt {

using predicates::orient2d;

Delaunay2Result delaunay2(std::span<const glm::dvec2> input, std::uint64_t seed) {
  Delaunay2Result result;
  result.stats = delaunay2Into(input, result.mesh, &result.vertexOfInput, seed);
  return result;
}

Delaunay2Stats delaunay2Into(std::span<const glm::dvec2> input, Mesh2& mesh,
                             std::vector<std::uint32_t>* vertexOfInput, std::uint64_t seed) {
  Delaunay2Stats stats;
  stats.inputPoints = input.size();
  for (std::size_t i = 0; i < input.size(); ++i)
    if (!std::isfinite(input[i].x) || !std::isfinite(input[i].y))
      throw InputError("point " + std::to_string(i + 1) + " has a coordinate that is not a finite number");

  // Duplicates are found by the insertion itself (the walk ends on the equal
  // vertex) instead of by sorting the input first, which took a tenth of the
  // construction at 10^6 points. Only the errors count distinct points.
  const auto distinctCount = [&] { return mergeDuplicates(input).points.size(); };
  const auto tooFew = [](std::size_t n) {
    return InputError("need at least 3 distinct points to triangulate, got " + std::to_string(n));
  };
  if (input.size() < 3)
    throw tooFew(distinctCount());

  const auto start = std::chrono::steady_clock::now();
  std::vector<std::uint32_t> order = brioHilbertOrder2(input, seed);
  // The first triangle: the first point, the first point unlike it, and the
  // first point not collinear with them. The ones skipped are inserted later.
  const glm::dvec2& a = input[order[0]];
  if (!bringForward(order, 1, [&](std::uint32_t i) { return input[i] != a; }))
    throw tooFew(1);
  const glm::dvec2& b = input[order[1]];
  if (!bringForward(order, 2, [&](std::uint32_t i) { return orient2d(a, b, input[i]) != 0; })) {
    const std::size_t n = distinctCount();
    throw n < 3 ? tooFew(n) : InputError("all " + std::to_string(n) + " distinct points are collinear");
  }

  // Built on flat arrays, then the half-edge mesh filled once; the ghost
  // triangles around the vertex at infinity are left out, which leaves the
  // triangulated convex hull, its boundary vertices the hull's.
  // Vertex k of the construction is input point order[k].
  //
  // The insertion is sequential. Meanwhile another thread sizes the mesh's
  // arrays for n points at most (3n edges, 2n faces): touching that much
  // fresh memory the first time is page faults, a tenth of the whole
  // construction at 10^6 points, which then cost no time of their own. The
  // fill's resize to the real counts only shrinks them, which keeps the
  // elements' default values: the mesh is the same as one sized after.
  if (mesh.n_vertices() > 0)
    mesh.clean();
  tbb::task_group presizing;
  const bool presize = usableThreads() > 1;
  if (presize)
    presizing.run([&] { mesh.resize(input.size(), 3 * input.size(), 2 * input.size()); });
  Triangulation2 tri;
  try {
    std::vector<glm::dvec2> sorted(input.size());
    for (std::size_t k = 0; k < order.size(); ++k)
      sorted[k] = input[order[k]];
    tri = triangulate2(sorted, stats);
  } catch (...) {
    presizing.wait();
    throw;
  }
  presizing.wait(); // rethrows the resize's bad_alloc, if any
  // Back to the contract's numbering (Delaunay2Result): vertex v is input
  // point v when there are no duplicates.
  InsertionNumbering<glm::dvec2> numbering = numberInserted(input, order, tri.duplicates);
  for (auto& t : tri.triangles)
    for (Triangulation2::Id& v : t.v)
      v = v == tri.ghost ? static_cast<Triangulation2::Id>(numbering.merged.points.size())
                         : numbering.vertexOfRank[v];
  tri.ghost = static_cast<Triangulation2::Id>(numbering.merged.points.size());
  stats.duplicates = numbering.merged.duplicates;
  if (vertexOfInput)
    *vertexOfInput = std::move(numbering.merged.indexOf);
  const auto built = std::chrono::steady_clock::now();
  meshFromTriangulation(tri, numbering.merged.points, mesh);
  stats.secondsBuild = std::chrono::duration<double>(built - start).count();
  stats.secondsFill = std::chrono::duration<double>(std::chrono::steady_clock::now() - built).count();
  return stats;
}

} // namespace vdt
