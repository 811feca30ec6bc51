#include "core/tri/delaunay2.h"

#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/points/merge_duplicates.h"
#include "core/points/spatial_sort.h"
#include "core/tri/mesh2_from_triangulation.h"
#include "core/tri/triangulation2.h"

#include <cmath>
#include <numeric>
#include <string>

namespace vdt {

using predicates::orient2d;

namespace {

// Relabels a triangulation built on the points in insertion order (vertex k
// is input point order[k]) with the contract's numbering (Delaunay2Result):
// the distinct input points in the order of their first occurrence, so
// vertex v is input point v when there are no duplicates. Fills
// vertexOfInput; returns the distinct points when some were duplicates
// (empty otherwise: the input is the mesh's points).
std::vector<glm::dvec2> numberAsInput(Triangulation2& tri, std::span<const std::uint32_t> order,
                                      std::span<const glm::dvec2> input,
                                      std::vector<std::uint32_t>& vertexOfInput) {
  using Id = Triangulation2::Id;
  constexpr Id kNone = 0xffffffffu;
  std::vector<Id> label(input.size() + 1); // by insertion rank
  std::vector<glm::dvec2> distinct;
  vertexOfInput.resize(input.size());
  if (tri.duplicates.empty()) {
    std::copy(order.begin(), order.end(), label.begin());
    std::iota(vertexOfInput.begin(), vertexOfInput.end(), 0u);
  } else {
    // Each input point's inserted equal (itself when it was inserted), as
    // an input index; then the inserted ones numbered by first occurrence.
    std::vector<Id> inserted(input.size());
    std::iota(inserted.begin(), inserted.end(), 0u);
    for (const auto& [point, vertex] : tri.duplicates)
      inserted[order[point]] = order[vertex];
    std::vector<Id> number(input.size(), kNone);
    distinct.reserve(input.size() - tri.duplicates.size());
    for (std::size_t i = 0; i < input.size(); ++i) {
      Id& n = number[inserted[i]];
      if (n == kNone) {
        n = static_cast<Id>(distinct.size());
        distinct.push_back(input[i]); // the first occurrence's coordinates (-0.0 and 0.0 are one point)
      }
      vertexOfInput[i] = n;
    }
    for (std::size_t k = 0; k < order.size(); ++k)
      label[k] = number[order[k]]; // kNone for a duplicate: no triangle has it
  }
  label[tri.ghost] = static_cast<Id>(tri.duplicates.empty() ? input.size() : distinct.size());
  tri.ghost = label[tri.ghost];
  for (auto& t : tri.triangles)
    for (Id& v : t.v)
      v = label[v];
  return distinct;
}

} // namespace

Delaunay2Result delaunay2(std::span<const glm::dvec2> input, std::uint64_t seed) {
  Delaunay2Result result;
  Delaunay2Stats& stats = result.stats;
  stats.inputPoints = input.size();
  for (std::size_t i = 0; i < input.size(); ++i)
    if (!std::isfinite(input[i].x) || !std::isfinite(input[i].y))
      throw InputError("point " + std::to_string(i + 1) + " has a coordinate that is not a finite number");

  // Duplicates are found by the insertion itself (the walk ends on the equal
  // vertex) instead of by sorting the input first, which took a tenth of the
  // construction at 10^6 points. Only the errors count distinct points.
  const auto distinctCount = [&] { return std::to_string(mergeDuplicates(input).points.size()); };
  if (input.size() < 3)
    throw InputError("need at least 3 distinct points to triangulate, got " + distinctCount());

  std::vector<std::uint32_t> order = brioHilbertOrder2(input, seed);
  // The first triangle: the first point, the first point unlike it, and the
  // first point not collinear with them. The ones skipped are inserted later.
  const glm::dvec2& a = input[order[0]];
  if (!bringForward(order, 1, [&](std::uint32_t i) { return input[i] != a; }))
    throw InputError("need at least 3 distinct points to triangulate, got 1");
  const glm::dvec2& b = input[order[1]];
  if (!bringForward(order, 2, [&](std::uint32_t i) { return orient2d(a, b, input[i]) != 0; })) {
    const std::string n = distinctCount();
    if (n == "2")
      throw InputError("need at least 3 distinct points to triangulate, got 2");
    throw InputError("all " + n + " distinct points are collinear");
  }

  // Built on flat arrays, then the half-edge mesh filled once; the ghost
  // triangles around the vertex at infinity are left out, which leaves the
  // triangulated convex hull, its boundary vertices the hull's.
  // Vertex k of the construction is input point order[k].
  std::vector<glm::dvec2> sorted(input.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    sorted[k] = input[order[k]];
  Triangulation2 tri = triangulate2(sorted, stats);
  sorted = {};
  const std::vector<glm::dvec2> distinct = numberAsInput(tri, order, input, result.vertexOfInput);
  stats.duplicates = tri.duplicates.size();
  result.mesh = meshFromTriangulation(tri, distinct.empty() ? input : std::span<const glm::dvec2>(distinct));
  return result;
}

} // namespace vdt
