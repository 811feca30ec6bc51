#include "optim/scheme/hull_refine2.h"

#include "core/exact/predicates.h"
#include "core/tri/delaunay2.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <queue>
#include <utility>
#include <vector>

namespace vdt {
namespace {

// The bulge of the new vertices outside their edge, as a fraction of its
// length at its middle; 16 times more where rounding still leaves a new
// vertex not strictly convex (a few ulps matter only for the shortest edges).
constexpr double kBulge = 0x1p-32;
constexpr int kBulgeTries = 4;

struct HullEdge {
  std::uint32_t a = 0, b = 0; // hull vertices, in the boundary halfedges' order
  std::uint32_t apex = 0;     // third vertex of the triangle on the edge
  std::vector<glm::dvec2> points;
  std::vector<std::uint32_t> movers; // the interior vertex that goes to each point
  bool flat = false;                 // the points lie exactly on the edge
};

double medianInteriorEdge(const Mesh2& mesh) {
  std::vector<double> length;
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e))
      continue;
    const auto h = mesh.halfedge_handle(e, 0);
    length.push_back(
        glm::length(pos2(mesh, mesh.to_vertex_handle(h)) - pos2(mesh, mesh.from_vertex_handle(h))));
  }
  if (length.empty())
    return 0.0;
  auto mid = length.begin() + static_cast<std::ptrdiff_t>(length.size() / 2);
  std::nth_element(length.begin(), mid, length.end());
  return *mid;
}

// The boundary loop (a point cloud's mesh has one), edge by edge.
std::vector<HullEdge> hullEdges(const Mesh2& mesh) {
  std::vector<HullEdge> edges;
  Mesh2::HalfedgeHandle first;
  for (auto h : mesh.halfedges())
    if (mesh.is_boundary(h)) {
      first = h;
      break;
    }
  if (!first.is_valid())
    return edges;
  auto h = first;
  do {
    HullEdge e;
    e.a = static_cast<std::uint32_t>(mesh.from_vertex_handle(h).idx());
    e.b = static_cast<std::uint32_t>(mesh.to_vertex_handle(h).idx());
    const auto inside = mesh.opposite_halfedge_handle(h);
    e.apex = static_cast<std::uint32_t>(mesh.to_vertex_handle(mesh.next_halfedge_handle(inside)).idx());
    edges.push_back(std::move(e));
    h = mesh.next_halfedge_handle(h);
  } while (h != first && edges.size() <= mesh.n_vertices());
  return edges;
}

// Where the points go along an edge of length L, as parameters in (0, 1):
// a spacing field that is `spacing` in the middle and grows from the ends
// at `grading` per unit length, starting there from the ends' own spacings
// (the shorter hull edge at each end), so that a short hull edge next to a
// long one is not followed by a piece several times its length. The points
// split the integral of 1 / spacing into equal parts (as a mesh size field
// places nodes along a curve); none when it rounds to one piece.
std::vector<double> chainParameters(double length, double startSpacing, double endSpacing, double spacing,
                                    double grading) {
  constexpr int kSamples = 256;
  const auto field = [&](double x) {
    return std::min({spacing, startSpacing + grading * x, endSpacing + grading * (length - x)});
  };
  std::vector<double> cumulative(kSamples + 1, 0.0);
  const double dx = length / kSamples;
  for (int i = 0; i < kSamples; ++i)
    cumulative[std::size_t(i + 1)] =
        cumulative[std::size_t(i)] + 0.5 * dx * (1.0 / field(i * dx) + 1.0 / field((i + 1) * dx));
  const double total = cumulative.back();
  const long pieces = std::lround(total);
  std::vector<double> t;
  for (long j = 1; j < pieces; ++j) {
    const double target = total * double(j) / double(pieces);
    const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), target);
    const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - cumulative.begin()));
    const double f = (target - cumulative[i - 1]) / (cumulative[i] - cumulative[i - 1]);
    t.push_back((double(i - 1) + f) / kSamples);
  }
  return t;
}

// The points at parameters t along a→b. First exactly on the edge, which
// rounding allows on an axis-aligned one: a flat chain (each point on a→b by
// exact orient2d) changes no corner's turn. Else bulged outwards (away from
// `inside`) by bulge·L·4t(1−t), as a chain that is strictly convex by exact
// orient2d: each point strictly outside a→b and each turn a→…→b towards the
// inside. bulge 0 asks for the flat chain.
bool placeChain(const glm::dvec2& a, const glm::dvec2& b, int inside, const std::vector<double>& ts,
                double bulge, std::vector<glm::dvec2>& out) {
  const glm::dvec2 d = b - a;
  const double length = glm::length(d);
  glm::dvec2 n(d.y / length, -d.x / length);
  if (predicates::orient2d(a, b, a + n) == inside)
    n = -n;
  out.clear();
  for (double t : ts)
    out.push_back(a + t * d + (bulge * length * 4.0 * t * (1.0 - t)) * n);
  const std::size_t k = out.size();
  for (std::size_t j = 0; j < k; ++j) {
    const glm::dvec2& before = j == 0 ? a : out[j - 1];
    const glm::dvec2& after = j + 1 == k ? b : out[j + 1];
    if (bulge == 0.0) {
      // On the edge, strictly between its neighbours in the chain.
      if (predicates::orient2d(a, b, out[j]) != 0 || glm::dot(out[j] - before, d) <= 0.0 ||
          glm::dot(after - out[j], d) <= 0.0)
        return false;
    } else if (predicates::orient2d(a, b, out[j]) != -inside ||
               predicates::orient2d(before, out[j], after) != inside) {
      return false;
    }
  }
  return true;
}

// The unused interior vertex nearest to q among those met first by a
// best-first search of the mesh's edges from `start`.
class NearestFree {
public:
  NearestFree(const Mesh2& mesh) : mesh_(mesh), seen_(mesh.n_vertices(), 0), used_(mesh.n_vertices(), 0) {
    for (auto v : mesh.vertices())
      if (mesh.is_boundary(v))
        used_[std::size_t(v.idx())] = 1;
  }
  void release(std::uint32_t v) { used_[v] = 0; }
  bool find(std::uint32_t start, const glm::dvec2& q, std::uint32_t& found) {
    using Item = std::pair<double, std::uint32_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    touched_.clear();
    auto push = [&](std::uint32_t v) {
      if (seen_[v] == 0) {
        seen_[v] = 1;
        touched_.push_back(v);
        const glm::dvec2 p = pos2(mesh_, Mesh2::VertexHandle(int(v)));
        open.emplace(glm::dot(p - q, p - q), v);
      }
    };
    push(start);
    bool ok = false;
    for (int expanded = 0; !open.empty() && expanded < 4096; ++expanded) {
      const std::uint32_t v = open.top().second;
      open.pop();
      if (used_[v] == 0) {
        found = v;
        used_[v] = 1;
        ok = true;
        break;
      }
      for (auto w : mesh_.vv_range(Mesh2::VertexHandle(int(v))))
        push(static_cast<std::uint32_t>(w.idx()));
    }
    for (auto v : touched_)
      seen_[v] = 0;
    return ok;
  }

private:
  const Mesh2& mesh_;
  std::vector<char> seen_, used_;
  std::vector<std::uint32_t> touched_;
};

void dropEdge(HullEdge& e, NearestFree& nearest) {
  for (auto m : e.movers)
    nearest.release(m);
  e.movers.clear();
  e.points.clear();
}

// Each hull vertex next to a bulged chain strictly convex in the new polygon
// (the new vertices are, by placeChain; flat chains turn no corner); an edge
// in a triple where that fails loses its points. Returns how many did.
std::size_t keepConvexCorners(const Mesh2& mesh, std::vector<HullEdge>& edges, int inside,
                              NearestFree& nearest) {
  std::size_t dropped = 0;
  const std::size_t m = edges.size();
  for (std::size_t i = 0; i < m; ++i) {
    HullEdge& e = edges[i];
    HullEdge& next = edges[(i + 1) % m];
    if ((e.points.empty() || e.flat) && (next.points.empty() || next.flat))
      continue; // the corner at e.b turns as it did
    const glm::dvec2 corner = pos2(mesh, Mesh2::VertexHandle(int(e.b)));
    const glm::dvec2 before = e.points.empty() ? pos2(mesh, Mesh2::VertexHandle(int(e.a))) : e.points.back();
    const glm::dvec2 after =
        next.points.empty() ? pos2(mesh, Mesh2::VertexHandle(int(next.b))) : next.points.front();
    if (predicates::orient2d(before, corner, after) != inside) {
      ++dropped;
      dropEdge(e.points.empty() ? next : e, nearest);
    }
  }
  return dropped;
}

} // namespace

HullRefineReport2 refineHull2(Mesh2& mesh, const HullRefineOptions2& options) {
  HullRefineReport2 report;
  report.spacing = options.spacingFactor * medianInteriorEdge(mesh);
  std::vector<HullEdge> edges = hullEdges(mesh);
  if (report.spacing <= 0.0 || edges.size() < 3)
    return report;
  const auto at = [&](std::uint32_t v) { return pos2(mesh, Mesh2::VertexHandle(int(v))); };
  const int inside = predicates::orient2d(at(edges[0].a), at(edges[0].b), at(edges[0].apex));
  std::size_t interior = 0;
  for (auto v : mesh.vertices())
    interior += mesh.is_boundary(v) ? 0 : 1;
  const auto budget = static_cast<std::size_t>(options.maxFractionMoved * double(interior));

  // Longest edges first, so that a spent budget leaves the shorter ones.
  std::vector<std::size_t> order(edges.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  const auto length = [&](const HullEdge& e) { return glm::length(at(e.b) - at(e.a)); };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return length(edges[x]) > length(edges[y]); });

  // Each hull vertex's own spacing: its shorter hull edge's length.
  std::vector<double> vertexSpacing(mesh.n_vertices(), report.spacing);
  for (const HullEdge& e : edges) {
    vertexSpacing[e.a] = std::min(vertexSpacing[e.a], length(e));
    vertexSpacing[e.b] = std::min(vertexSpacing[e.b], length(e));
  }
  NearestFree nearest(mesh);
  std::size_t moved = 0;
  for (std::size_t i : order) {
    HullEdge& e = edges[i];
    const std::vector<double> ts =
        chainParameters(length(e), vertexSpacing[e.a], vertexSpacing[e.b], report.spacing, options.grading);
    if (ts.empty())
      continue;
    bool placed = e.flat = placeChain(at(e.a), at(e.b), inside, ts, 0.0, e.points);
    double bulge = kBulge;
    for (int tries = 0; tries < kBulgeTries && !placed; ++tries, bulge *= 16.0)
      placed = placeChain(at(e.a), at(e.b), inside, ts, bulge, e.points);
    if (!placed || moved + ts.size() > budget) {
      e.points.clear();
      ++report.edgesKept;
      continue;
    }
    // Vertices still on the hull's own edges' ends are never taken.
    for (const auto& q : e.points) {
      std::uint32_t v = 0;
      if (!nearest.find(e.apex, q, v))
        break;
      e.movers.push_back(v);
    }
    if (e.movers.size() != e.points.size()) {
      dropEdge(e, nearest);
      ++report.edgesKept;
      continue;
    }
    moved += e.movers.size();
  }
  while (const std::size_t dropped = keepConvexCorners(mesh, edges, inside, nearest))
    report.edgesKept += dropped;

  std::vector<glm::dvec2> points;
  points.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices())
    points.push_back(pos2(mesh, v));
  std::size_t hullSize = 0;
  for (const HullEdge& e : edges) {
    for (std::size_t j = 0; j < e.movers.size(); ++j)
      points[e.movers[j]] = e.points[j];
    hullSize += 1 + e.movers.size();
    report.edgesSplit += e.movers.empty() ? 0 : 1;
    report.verticesMoved += e.movers.size();
  }
  if (report.verticesMoved == 0)
    return report;

  // The new mesh must be the old one's domain with the moved vertices on its
  // boundary: every vertex kept (none merged), each under its index.
  Mesh2 rebuilt;
  std::vector<std::uint32_t> vertexOfInput;
  delaunay2Into(points, rebuilt, &vertexOfInput);
  bool same = rebuilt.n_vertices() == mesh.n_vertices();
  for (std::size_t i = 0; same && i < vertexOfInput.size(); ++i)
    same = vertexOfInput[i] == i;
  std::size_t boundary = 0;
  for (auto v : rebuilt.vertices())
    boundary += rebuilt.is_boundary(v) ? 1 : 0;
  for (const HullEdge& e : edges) {
    same = same && rebuilt.is_boundary(Mesh2::VertexHandle(int(e.a)));
    for (auto m : e.movers)
      same = same && rebuilt.is_boundary(Mesh2::VertexHandle(int(m)));
  }
  if (!same || boundary != hullSize) {
    report.edgesKept += report.edgesSplit;
    report.edgesSplit = report.verticesMoved = 0;
    return report;
  }
  mesh = rebuilt;
  return report;
}

} // namespace vdt
