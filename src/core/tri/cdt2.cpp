#include "core/tri/cdt2.h"

#include "core/base/errors.h"
#include "core/tri/cdt2_detail.h"
#include "core/tri/constraints2.h"
#include "core/tri/delaunay2.h"

#include <algorithm>
#include <string>
#include <utility>

namespace vdt {
namespace cdt2 {

std::string describeSegment(const Pslg& pslg, std::size_t k) {
  const auto& s = pslg.segments[k];
  std::string where = k < pslg.segmentLine.size() ? "line " + std::to_string(pslg.segmentLine[k]) + ": " : "";
  return "segment " + std::to_string(k + pslg.segmentBase) + " (" + where + "points " +
         std::to_string(s[0] + pslg.pointBase) + " and " + std::to_string(s[1] + pslg.pointBase) + ")";
}

} // namespace cdt2

namespace {

[[noreturn]] void failAtSegment(const Pslg& pslg, std::size_t k, const std::string& message) {
  if (!pslg.source.empty() && k < pslg.segmentLine.size())
    throw InputError(pslg.source, pslg.segmentLine[k], message);
  throw InputError((pslg.source.empty() ? "" : pslg.source + ": ") + message);
}

// The segments between mesh vertices, in input order, each pair once.
std::vector<cdt2::VertexSegment> vertexSegments(const Pslg& pslg, std::span<const std::uint32_t> vertexOf,
                                                std::size_t& duplicates) {
  std::vector<cdt2::VertexSegment> result;
  result.reserve(pslg.segments.size());
  for (std::size_t k = 0; k < pslg.segments.size(); ++k) {
    const auto [i, j] = pslg.segments[k];
    if (i >= pslg.points.size() || j >= pslg.points.size())
      failAtSegment(pslg, k,
                    cdt2::describeSegment(pslg, k) + " refers to a point that does not exist (there are " +
                        std::to_string(pslg.points.size()) + ")");
    if (vertexOf[i] == vertexOf[j])
      failAtSegment(pslg, k,
                    cdt2::describeSegment(pslg, k) +
                        (i == j ? " joins a point to itself" : " joins two points at the same position"));
    result.push_back({{vertexOf[i], vertexOf[j]}, k});
  }
  // A repeated pair would be recovered twice for nothing; the first one stays
  // so that messages name the segment the author wrote first.
  std::vector<std::size_t> order(result.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    order[k] = k;
  const auto key = [&](std::size_t k) { return std::minmax(result[k].ends[0], result[k].ends[1]); };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return key(x) < key(y); });
  std::vector<char> keep(result.size(), 1);
  for (std::size_t k = 1; k < order.size(); ++k)
    if (key(order[k]) == key(order[k - 1]))
      keep[order[k]] = 0;
  std::vector<cdt2::VertexSegment> unique;
  for (std::size_t k = 0; k < result.size(); ++k)
    if (keep[k])
      unique.push_back(result[k]);
  duplicates = result.size() - unique.size();
  return unique;
}

} // namespace

Cdt2Result constrainedDelaunay2(const Pslg& pslg) {
  Cdt2Result result;
  Cdt2Stats& stats = result.stats;
  stats.inputPoints = pslg.points.size();
  stats.inputSegments = pslg.segments.size();

  Mesh2& mesh = result.mesh; // built in place (delaunay2Into says why)
  stats.duplicatePoints = delaunay2Into(pslg.points, mesh, &result.vertexOfInput).duplicates;

  const std::vector<cdt2::VertexSegment> segments =
      vertexSegments(pslg, result.vertexOfInput, stats.duplicateSegments);
  stats.recoveryFlips = cdt2::recoverSegments(mesh, segments, pslg);

  const cdt2::Carving carved = cdt2::carveDomain(mesh, pslg, result.vertexOfInput);
  stats.removedTriangles = carved.triangles;
  stats.removedVertices = carved.vertices;
  stats.holesOutsideHull = carved.holesOutsideHull;
  if (mesh.n_faces() == 0)
    throw InputError((pslg.source.empty() ? "" : pslg.source + ": ") +
                     "no triangle is left inside the domain: every one is outside the outer boundary or "
                     "in a hole (is the outer boundary a closed chain of segments?)");

  stats.lawsonFlips = cdt2::flipToCdt(mesh);
  for (auto e : mesh.edges())
    stats.constrainedEdges += isConstrained(mesh, e) ? 1 : 0;
  return result;
}

} // namespace vdt
