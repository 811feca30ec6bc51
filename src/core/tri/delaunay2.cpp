#include "core/tri/delaunay2.h"

#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/points/merge_duplicates.h"
#include "core/points/spatial_sort.h"
#include "core/tri/flips2.h"

#include <algorithm>
#include <numeric>
#include <string>

namespace vdt {
namespace {

using VH = Mesh2::VertexHandle;
using FH = Mesh2::FaceHandle;
using HH = Mesh2::HalfedgeHandle;
using predicates::incircle;
using predicates::orient2d;

// For collinear a, b, p: is p strictly inside the segment ab?
bool strictlyBetween(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p) {
  if (a.x != b.x)
    return (a.x < p.x && p.x < b.x) || (b.x < p.x && p.x < a.x);
  return (a.y < p.y && p.y < b.y) || (b.y < p.y && p.y < a.y);
}

class Builder {
public:
  Builder(Mesh2& mesh, std::span<const glm::dvec2> pts, VH ghost, Delaunay2Stats& stats)
      : mesh_(mesh), pts_(pts), ghost_(ghost), stats_(stats) {}

  void makeFirstTriangle(VH a, VH b, VH c) {
    if (orient2d(p(a), p(b), p(c)) < 0)
      std::swap(b, c);
    // Ghost triangle (x, y, ∞) lies on the left of x→y: outside the hull.
    mesh_.add_face(a, b, c);
    mesh_.add_face(b, a, ghost_);
    mesh_.add_face(c, b, ghost_);
    mesh_.add_face(a, c, ghost_);
    last_ = a;
  }

  void insert(VH v) {
    const Location loc = locate(p(v));
    if (loc.kind == Location::OnVertex)
      return; // unreachable after de-duplication
    if (loc.kind == Location::InFace) {
      mesh_.split(loc.face, v);
    } else {
      mesh_.split(mesh_.edge_handle(loc.edge), v);
      ++stats_.edgeSplits;
    }
    restoreDelaunay(v);
    last_ = v;
  }

private:
  struct Location {
    enum Kind { InFace, OnEdge, OnVertex } kind;
    FH face;
    HH edge;
  };

  const glm::dvec2& p(VH v) const { return pts_[v.idx()]; }

  // Visibility walk from the last inserted vertex. In a Delaunay
  // triangulation it terminates for any choice among the crossable edges;
  // rotating the first edge tested keeps it from favouring one direction.
  Location locate(const glm::dvec2& q) {
    FH f = mesh_.face_handle(mesh_.halfedge_handle(last_));
    for (;;) {
      ++stats_.walkSteps;
      HH h[3];
      h[0] = mesh_.halfedge_handle(f);
      h[1] = mesh_.next_halfedge_handle(h[0]);
      h[2] = mesh_.next_halfedge_handle(h[1]);
      VH v[3] = {mesh_.from_vertex_handle(h[0]), mesh_.from_vertex_handle(h[1]),
                 mesh_.from_vertex_handle(h[2])};
      int g = v[0] == ghost_ ? 0 : v[1] == ghost_ ? 1 : v[2] == ghost_ ? 2 : -1;
      if (g >= 0) {
        const int i = (g + 1) % 3; // the finite edge v[i] → v[i+1]
        const glm::dvec2 &a = p(v[i]), &b = p(v[(i + 1) % 3]);
        const int o = orient2d(a, b, q);
        if (o > 0)
          return {Location::InFace, f, HH()};
        if (o == 0 && strictlyBetween(a, b, q))
          return {Location::OnEdge, FH(), h[i]};
        f = mesh_.face_handle(mesh_.opposite_halfedge_handle(h[i]));
        continue;
      }
      const int first = static_cast<int>(rotation_++ % 3);
      int zeros = 0, zeroEdge = -1;
      bool crossed = false;
      for (int k = 0; k < 3; ++k) {
        const int i = (first + k) % 3;
        const int o = orient2d(p(v[i]), p(v[(i + 1) % 3]), q);
        if (o < 0) {
          f = mesh_.face_handle(mesh_.opposite_halfedge_handle(h[i]));
          crossed = true;
          break;
        }
        if (o == 0) {
          ++zeros;
          zeroEdge = i;
        }
      }
      if (crossed)
        continue;
      if (zeros == 0)
        return {Location::InFace, f, HH()};
      if (zeros == 1)
        return {Location::OnEdge, FH(), h[zeroEdge]};
      return {Location::OnVertex, FH(), HH()};
    }
  }

  // Should edge x→y of triangle (x, y, v) be flipped, d being the vertex
  // across it? The circle of a ghost triangle is the open half-plane outside
  // its finite edge; flipping towards a ghost needs d strictly outside, since
  // a collinear d would give a zero-area triangle.
  bool illegal(VH x, VH y, VH v, VH d) const {
    if (d == ghost_)
      return false;
    if (x == ghost_)
      return orient2d(p(y), p(v), p(d)) > 0;
    if (y == ghost_)
      return orient2d(p(v), p(x), p(d)) > 0;
    return incircle(p(x), p(y), p(v), p(d)) > 0;
  }

  // Lawson flips outwards from the new vertex v: every edge opposite v is
  // tested, and a flip exposes two new edges opposite v.
  void restoreDelaunay(VH v) {
    stack_.clear();
    for (auto voh = mesh_.voh_iter(v); voh.is_valid(); ++voh)
      stack_.push_back(mesh_.next_halfedge_handle(*voh));
    while (!stack_.empty()) {
      const HH h = stack_.back();
      stack_.pop_back();
      const VH x = mesh_.from_vertex_handle(h), y = mesh_.to_vertex_handle(h);
      const HH o = mesh_.opposite_halfedge_handle(h);
      const VH d = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(o));
      if (!illegal(x, y, v, d))
        continue;
      flipEdge(mesh_, mesh_.edge_handle(h));
      ++stats_.flips;
      // The edge now joins v and d; find its v→d half.
      HH vd = mesh_.halfedge_handle(mesh_.edge_handle(h), 0);
      if (mesh_.from_vertex_handle(vd) != v)
        vd = mesh_.opposite_halfedge_handle(vd);
      stack_.push_back(mesh_.next_halfedge_handle(vd));
      stack_.push_back(mesh_.prev_halfedge_handle(mesh_.opposite_halfedge_handle(vd)));
    }
  }

  Mesh2& mesh_;
  std::span<const glm::dvec2> pts_;
  VH ghost_;
  Delaunay2Stats& stats_;
  VH last_;
  std::uint64_t rotation_ = 0;
  std::vector<HH> stack_;
};

} // namespace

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

  Mesh2& mesh = result.mesh;
  mesh.reserve(pts.size() + 1, 3 * pts.size() + 3, 2 * pts.size() + 2);
  for (const auto& q : pts)
    mesh.add_vertex({q.x, q.y, 0.0});
  const VH ghost = mesh.add_vertex({0.0, 0.0, 0.0});

  Builder builder(mesh, pts, ghost, stats);
  builder.makeFirstTriangle(VH(static_cast<int>(order[0])), VH(static_cast<int>(order[1])),
                            VH(static_cast<int>(order[2])));
  for (std::size_t k = 3; k < order.size(); ++k)
    builder.insert(VH(static_cast<int>(order[k])));

  // Dropping the vertex at infinity removes the ghost triangles and leaves
  // the triangulated convex hull; its boundary vertices are the hull's.
  mesh.delete_vertex(ghost, false);
  mesh.garbage_collection();
  return result;
}

} // namespace vdt
