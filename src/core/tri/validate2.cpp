#include "core/tri/validate2.h"

#include "core/exact/predicates.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <utility>
#include <vector>

namespace vdt {
namespace {

using predicates::incircle;
using predicates::orient2d;

// Indices of all points on the convex hull boundary, collinear ones included
// (Andrew's monotone chain with exact orientation).
std::vector<int> hullPointsWithCollinear(const std::vector<glm::dvec2>& pts) {
  std::vector<int> idx(pts.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](int a, int b) {
    return pts[a].x < pts[b].x || (pts[a].x == pts[b].x && pts[a].y < pts[b].y);
  });
  std::vector<int> hull;
  auto chain = [&](auto begin, auto end) {
    const std::size_t base = hull.size();
    for (auto it = begin; it != end; ++it) {
      while (hull.size() >= base + 2 && orient2d(pts[hull[hull.size() - 2]], pts[hull.back()], pts[*it]) < 0)
        hull.pop_back();
      hull.push_back(*it);
    }
  };
  chain(idx.begin(), idx.end());
  chain(idx.rbegin(), idx.rend());
  std::sort(hull.begin(), hull.end());
  hull.erase(std::unique(hull.begin(), hull.end()), hull.end());
  return hull;
}

// The convex hull's area by the shoelace formula over the hull vertices in
// angular order (strict hull corners suffice; collinear points add no area).
double convexHullArea(const std::vector<glm::dvec2>& pts) {
  double hullArea = 0.0;
  std::vector<int> idx(pts.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](int a, int b) {
    return pts[a].x < pts[b].x || (pts[a].x == pts[b].x && pts[a].y < pts[b].y);
  });
  std::vector<int> h;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t base = h.size();
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const int i = pass == 0 ? idx[k] : idx[idx.size() - 1 - k];
      while (h.size() >= base + 2 && orient2d(pts[h[h.size() - 2]], pts[h.back()], pts[i]) <= 0)
        h.pop_back();
      h.push_back(i);
    }
    h.pop_back();
  }
  for (std::size_t k = 0; k < h.size(); ++k) {
    const auto& a = pts[h[k]];
    const auto& b = pts[h[(k + 1) % h.size()]];
    hullArea += 0.5 * (a.x * b.y - a.y * b.x);
  }
  return hullArea;
}

// The area inside the boundary loops (holes taken out) by the shoelace
// formula: the boundary halfedges run clockwise, each opposite a
// counter-clockwise triangle's.
double enclosedArea(const Mesh2& mesh, const std::vector<glm::dvec2>& pts) {
  double area = 0.0;
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_boundary(h))
      continue;
    const auto& a = pts[static_cast<std::size_t>(mesh.from_vertex_handle(h).idx())];
    const auto& b = pts[static_cast<std::size_t>(mesh.to_vertex_handle(h).idx())];
    area -= 0.5 * (a.x * b.y - a.y * b.x);
  }
  return area;
}

} // namespace

Validation validate2(const Mesh2& mesh, const ValidateOptions& options) {
  ValidationReport rep;
  if (mesh.n_faces() == 0) {
    rep.add("mesh has no triangles");
    return std::move(rep).finish();
  }
  for (auto h : mesh.halfedges()) {
    if (mesh.opposite_halfedge_handle(mesh.opposite_halfedge_handle(h)) != h)
      rep.add("opposite of opposite differs");
    if (mesh.prev_halfedge_handle(mesh.next_halfedge_handle(h)) != h)
      rep.add("prev of next differs");
    if (mesh.from_vertex_handle(h) != mesh.to_vertex_handle(mesh.opposite_halfedge_handle(h)))
      rep.add("halfedge endpoints disagree with its opposite");
    if (!mesh.is_boundary(h)) {
      auto n3 = mesh.next_halfedge_handle(mesh.next_halfedge_handle(mesh.next_halfedge_handle(h)));
      if (n3 != h)
        rep.add("a face is not a triangle");
      if (mesh.face_handle(mesh.next_halfedge_handle(h)) != mesh.face_handle(h))
        rep.add("face cycle leaves its face");
    }
  }
  for (auto v : mesh.vertices())
    if (mesh.is_isolated(v))
      rep.add("isolated vertex " + std::to_string(v.idx()));

  std::vector<glm::dvec2> pts(mesh.n_vertices());
  for (auto v : mesh.vertices())
    pts[static_cast<std::size_t>(v.idx())] = pos2(mesh, v);

  double area = 0.0;
  for (auto f : mesh.faces()) {
    auto fv = mesh.cfv_iter(f);
    const glm::dvec2 a = pts[static_cast<std::size_t>((fv++)->idx())];
    const glm::dvec2 b = pts[static_cast<std::size_t>((fv++)->idx())];
    const glm::dvec2 c = pts[static_cast<std::size_t>(fv->idx())];
    if (orient2d(a, b, c) <= 0)
      rep.addNotPositive("triangle " + std::to_string(f.idx()) + " is not positively oriented");
    area += 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  }

  // One boundary loop, holding exactly the hull points when the hull is required.
  std::vector<char> onBoundary(pts.size(), 0);
  std::size_t loops = 0;
  std::vector<char> seen(mesh.n_halfedges(), 0);
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_boundary(h) || seen[static_cast<std::size_t>(h.idx())])
      continue;
    ++loops;
    for (auto k = h; !seen[static_cast<std::size_t>(k.idx())]; k = mesh.next_halfedge_handle(k)) {
      seen[static_cast<std::size_t>(k.idx())] = 1;
      onBoundary[static_cast<std::size_t>(mesh.from_vertex_handle(k).idx())] = 1;
    }
  }
  // A convex hull is one loop; a domain has one more per hole.
  if (options.requireConvexHull ? loops != 1 : loops < 1)
    rep.add("expected " + std::string(options.requireConvexHull ? "one boundary loop" : "a boundary loop") +
            ", found " + std::to_string(loops));
  if (options.requireConvexHull) {
    const std::vector<int> hull = hullPointsWithCollinear(pts);
    std::vector<char> onHull(pts.size(), 0);
    for (int i : hull)
      onHull[static_cast<std::size_t>(i)] = 1;
    if (onHull != onBoundary)
      rep.add("boundary vertices differ from the convex hull's points");
  }

  const long euler = static_cast<long>(mesh.n_vertices()) - static_cast<long>(mesh.n_edges()) +
                     static_cast<long>(mesh.n_faces());
  // A disk with h holes (h + 1 boundary loops) has V - E + F = 1 - h.
  const long diskEuler = 2 - static_cast<long>(std::max<std::size_t>(loops, 1));
  if (euler != diskEuler)
    rep.add("Euler characteristic " + std::to_string(euler) + ", a disk with " + std::to_string(loops - 1) +
            " holes has " + std::to_string(diskEuler));

  const double expected = options.requireConvexHull ? convexHullArea(pts) : enclosedArea(mesh, pts);
  if (!(std::abs(area - expected) <= 1e-9 * std::abs(expected))) {
    std::ostringstream s;
    s.precision(17);
    s << "triangle areas sum to " << area
      << (options.requireConvexHull ? ", hull area is " : ", the boundary encloses ") << expected;
    rep.add(s.str());
  }

  if (options.requireDelaunay) {
    for (auto e : mesh.edges()) {
      if (mesh.is_boundary(e) || mesh.status(e).feature()) // constraints are not flipped
        continue;
      const auto h = mesh.halfedge_handle(e, 0);
      const auto& a = pts[static_cast<std::size_t>(mesh.from_vertex_handle(h).idx())];
      const auto& b = pts[static_cast<std::size_t>(mesh.to_vertex_handle(h).idx())];
      const auto& c =
          pts[static_cast<std::size_t>(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)).idx())];
      const auto& d = pts[static_cast<std::size_t>(
          mesh.to_vertex_handle(mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(h))).idx())];
      if (incircle(a, b, c, d) > 0)
        rep.addNotDelaunay("edge " + std::to_string(e.idx()) + " is not locally Delaunay");
    }
  }
  return std::move(rep).finish();
}

} // namespace vdt
