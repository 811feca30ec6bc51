#include "core/tri/validate2.h"

#include "core/exact/predicates.h"

#include <algorithm>
#include <array>
#include <numeric>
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

// The boundary loop must be the hull's boundary: locally convex (no right
// turn; a straight vertex strictly between its neighbours) and turning once.
// The boundary halfedges run clockwise, so the direction of travel turns
// clockwise by less than pi at each vertex, and the loop turns as many times
// as the direction passes from the upper half-turn [0, pi) to the lower,
// counted exactly with comparisons of coordinates. With its vertices the
// hull's points (checked by the caller) the loop is then the hull's
// boundary, and the positive triangles, paired along interior edges, cover
// the hull exactly once: no area sum needed (the floating one this replaces
// false-alarmed on nearly collinear points, issue 13).
void checkHullLoop(const Mesh2& mesh, const std::vector<glm::dvec2>& pts, ValidationReport& rep) {
  std::vector<glm::dvec2> loop;
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_boundary(h))
      continue;
    // Bounded by the halfedge count, should the links be broken (reported).
    for (auto k = h; (loop.empty() || k != h) && loop.size() <= mesh.n_halfedges();
         k = mesh.next_halfedge_handle(k))
      loop.push_back(pts[static_cast<std::size_t>(mesh.from_vertex_handle(k).idx())]);
    break;
  }
  const std::size_t n = loop.size();
  if (n < 3)
    return; // no loop: reported by the caller
  auto upper = [](const glm::dvec2& from, const glm::dvec2& to) {
    return to.y > from.y || (to.y == from.y && to.x > from.x);
  };
  std::size_t turns = 0, bad = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec2 &p = loop[i], &q = loop[(i + 1) % n], &r = loop[(i + 2) % n];
    const int o = orient2d(p, q, r);
    const bool between = (p.x < q.x && q.x < r.x) || (p.x > q.x && q.x > r.x) ||
                         (p.x == q.x && q.x == r.x && ((p.y < q.y && q.y < r.y) || (p.y > q.y && q.y > r.y)));
    if (o > 0 || (o == 0 && !between)) {
      if (bad++ == 0)
        rep.add("boundary is not convex at (" + std::to_string(q.x) + ", " + std::to_string(q.y) + ")");
    }
    if (upper(p, q) && !upper(q, r))
      ++turns;
  }
  if (bad == 0 && turns != 1)
    rep.add("boundary loop winds " + std::to_string(turns) + " times round the hull, not once");
}

// The triangles must cover one point once, counted exactly: x, the first
// triangle's vertex a pushed into it, x = a + e(b - a) + e^2(c - a) for an
// infinitesimal e > 0. orient2d is affine in its last point, so x's side of
// a line is that of the first of a, b, c off it (see validate3's
// checkCoverage for why a sum of areas cannot tell this).
void checkCoverage(const Mesh2& mesh, const std::vector<glm::dvec2>& pts, ValidationReport& rep) {
  auto corners = [&](Mesh2::FaceHandle f) {
    std::array<glm::dvec2, 3> c;
    int k = 0;
    for (auto v : mesh.fv_range(f))
      c[static_cast<std::size_t>(k++)] = pts[static_cast<std::size_t>(v.idx())];
    return c;
  };
  const auto first = *mesh.faces().begin();
  const auto x = corners(first);
  auto side = [&](const glm::dvec2& p, const glm::dvec2& q) {
    for (const auto& w : x)
      if (const int o = orient2d(p, q, w); o != 0)
        return o;
    return 0;
  };
  std::size_t cover = 0;
  for (auto f : mesh.faces()) {
    const auto [a, b, c] = corners(f);
    if (side(a, b) > 0 && side(b, c) > 0 && side(c, a) > 0)
      ++cover;
  }
  if (cover != 1)
    rep.add("the triangles cover a point inside triangle " + std::to_string(first.idx()) + " " +
            std::to_string(cover) + " times, not once (the boundary winds round it " + std::to_string(cover) +
            " times)");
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

  for (auto f : mesh.faces()) {
    auto fv = mesh.cfv_iter(f);
    const glm::dvec2 a = pts[static_cast<std::size_t>((fv++)->idx())];
    const glm::dvec2 b = pts[static_cast<std::size_t>((fv++)->idx())];
    const glm::dvec2 c = pts[static_cast<std::size_t>(fv->idx())];
    if (orient2d(a, b, c) <= 0)
      rep.addNotPositive("triangle " + std::to_string(f.idx()) + " is not positively oriented");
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

  // Without the hull, the area the boundary encloses is the triangles' area
  // by the halfedge pairing alone, so an area sum has nothing to compare;
  // the cover count at one point (as validate3's) still catches a boundary
  // that winds twice there.
  if (options.requireConvexHull && loops == 1)
    checkHullLoop(mesh, pts, rep);
  else if (rep.count() == 0)
    checkCoverage(mesh, pts, rep);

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
