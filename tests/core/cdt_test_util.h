#pragma once
// Checks of a constrained Delaunay triangulation that do not trust the code
// under test: exact predicates on the mesh, and the domain decided by the
// test's own point-in-polygon (winding number by exact orient2d).
#include "core/exact/predicates.h"
#include "core/tri/cdt2.h"
#include "core/tri/constraints2.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>
#include <vector>

namespace vdt::testing {

using Polygon = std::vector<glm::dvec2>;

// Winding number of closed polygon `poly` around q (q not on it), exact.
inline int winding(const Polygon& poly, const glm::dvec2& q) {
  int w = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const glm::dvec2 &p = poly[i], &r = poly[(i + 1) % poly.size()];
    if (p.y <= q.y && r.y > q.y && predicates::orient2d(p, r, q) > 0)
      ++w;
    else if (p.y > q.y && r.y <= q.y && predicates::orient2d(p, r, q) < 0)
      --w;
  }
  return w;
}

// A domain the test knows independently of the PSLG: an outer polygon less
// hole polygons.
struct Domain {
  Polygon outer;
  std::vector<Polygon> holes;

  bool contains(const glm::dvec2& q) const {
    if (winding(outer, q) == 0)
      return false;
    return std::none_of(holes.begin(), holes.end(), [&](const Polygon& h) { return winding(h, q) != 0; });
  }
};

inline double signedArea(const Polygon& poly) {
  double a = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const glm::dvec2 &p = poly[i], &r = poly[(i + 1) % poly.size()];
    a += p.x * r.y - p.y * r.x;
  }
  return a / 2;
}

inline double area(const Domain& d) {
  double a = std::abs(signedArea(d.outer));
  for (const auto& h : d.holes)
    a -= std::abs(signedArea(h));
  return a;
}

// Triangles and edges as coordinates, so that meshes with different vertex
// numbering compare equal when they are the same triangulation.
using Key = std::pair<double, double>;
using TriangleKey = std::array<Key, 3>;
using EdgeKey = std::array<Key, 2>;

inline Key key(const glm::dvec2& p) {
  return {p.x, p.y};
}

inline std::set<TriangleKey> triangleKeys(const Mesh2& mesh) {
  std::set<TriangleKey> s;
  for (auto f : mesh.faces()) {
    TriangleKey t{};
    int k = 0;
    for (auto v : mesh.fv_range(f))
      t[static_cast<std::size_t>(k++)] = key(pos2(mesh, v));
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end()); // keeps the orientation
    s.insert(t);
  }
  return s;
}

inline std::set<EdgeKey> constrainedEdgeKeys(const Mesh2& mesh) {
  std::set<EdgeKey> s;
  for (auto e : mesh.edges())
    if (isConstrained(mesh, e)) {
      const auto h = mesh.halfedge_handle(e, 0);
      EdgeKey k{key(pos2(mesh, mesh.from_vertex_handle(h))), key(pos2(mesh, mesh.to_vertex_handle(h)))};
      std::sort(k.begin(), k.end());
      s.insert(k);
    }
  return s;
}

// For collinear a, b, p: is p strictly between a and b?
inline bool strictlyBetween(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p) {
  if (a.x != b.x)
    return std::min(a.x, b.x) < p.x && p.x < std::max(a.x, b.x);
  return std::min(a.y, b.y) < p.y && p.y < std::max(a.y, b.y);
}

// The pieces of segment s between consecutive input points on it.
inline std::vector<EdgeKey> segmentPieces(const Pslg& pslg, const std::array<std::uint32_t, 2>& s) {
  const glm::dvec2 a = pslg.points[s[0]], b = pslg.points[s[1]];
  std::vector<glm::dvec2> on{a, b};
  for (const auto& p : pslg.points)
    if (predicates::orient2d(a, b, p) == 0 && strictlyBetween(a, b, p))
      on.push_back(p);
  std::sort(on.begin(), on.end(), [](const glm::dvec2& x, const glm::dvec2& y) { return key(x) < key(y); });
  on.erase(std::unique(on.begin(), on.end()), on.end());
  std::vector<EdgeKey> pieces;
  for (std::size_t i = 0; i + 1 < on.size(); ++i)
    pieces.push_back({key(on[i]), key(on[i + 1])});
  return pieces;
}

// Everything that makes `r` the CDT of `pslg` on `domain`, decided exactly
// except the area (relative `areaTolerance`, 0 for exact sums).
inline void expectConstrainedDelaunay(const Pslg& pslg, const Domain& domain, const Cdt2Result& r,
                                      double areaTolerance) {
  const Mesh2& mesh = r.mesh;
  ASSERT_GT(mesh.n_faces(), 0u);
  double total = 0;
  std::size_t notPositive = 0, outside = 0;
  for (auto f : mesh.faces()) {
    std::array<glm::dvec2, 3> p;
    int k = 0;
    for (auto v : mesh.fv_range(f))
      p[static_cast<std::size_t>(k++)] = pos2(mesh, v);
    notPositive += predicates::orient2d(p[0], p[1], p[2]) > 0 ? 0 : 1;
    outside += domain.contains((p[0] + p[1] + p[2]) / 3.0) ? 0 : 1;
    total += ((p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[1].y - p[0].y) * (p[2].x - p[0].x)) / 2;
  }
  EXPECT_EQ(notPositive, 0u);
  EXPECT_EQ(outside, 0u) << "triangles whose centroid is outside the domain or in a hole";
  if (areaTolerance == 0)
    EXPECT_EQ(total, area(domain));
  else
    EXPECT_NEAR(total, area(domain), areaTolerance * area(domain));

  std::size_t notDelaunay = 0;
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e) || isConstrained(mesh, e))
      continue;
    const EdgeQuad q = edgeQuad(mesh, e);
    notDelaunay += predicates::incircle(q.a, q.b, q.c, q.d) > 0 ? 1 : 0;
  }
  EXPECT_EQ(notDelaunay, 0u) << "unconstrained edges with the opposite vertex strictly inside the circle";

  // Constrained edges: exactly the pieces of the segments, those in the
  // domain's closure (the test's segments all are).
  std::set<EdgeKey> pieces;
  for (const auto& s : pslg.segments)
    for (const auto& piece : segmentPieces(pslg, s))
      pieces.insert(piece);
  EXPECT_EQ(constrainedEdgeKeys(mesh), pieces);
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) {
      EXPECT_TRUE(isConstrained(mesh, e)) << "a boundary edge that is not a segment";
    }
  }

  // Every input point in the domain is a vertex where it was; every other one is gone.
  ASSERT_EQ(r.vertexOfInput.size(), pslg.points.size());
  std::set<Key> onSegment; // on the boundary or an interior segment: kept, whatever contains() says
  for (const auto& piece : pieces)
    onSegment.insert({piece[0], piece[1]});
  for (std::size_t i = 0; i < pslg.points.size(); ++i) {
    const std::uint32_t v = r.vertexOfInput[i];
    if (v == Cdt2Result::kNoVertex) {
      EXPECT_FALSE(domain.contains(pslg.points[i]) || onSegment.count(key(pslg.points[i])))
          << "point " << i << " in the domain was removed";
      continue;
    }
    ASSERT_LT(v, mesh.n_vertices());
    EXPECT_EQ(pos2(mesh, Mesh2::VertexHandle(static_cast<int>(v))), pslg.points[i]);
    if (!onSegment.count(key(pslg.points[i]))) {
      EXPECT_TRUE(domain.contains(pslg.points[i])) << "point " << i << " outside the domain was kept";
    }
  }
}

} // namespace vdt::testing
