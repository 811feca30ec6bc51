#include "optim/scheme/boundary_curve2.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

namespace vdt {
namespace {

// The unit tangent at b of the circle through a, b, c (the loop's direction,
// a to c); the chord's direction when they are collinear.
glm::dvec2 circleTangent(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  // The tangent at b is the reflection of the chord ba's direction about the
  // bisector: t ∝ |bc|²·(b − a) + |ab|²·(c − b) (a standard identity).
  const glm::dvec2 u = b - a, w = c - b;
  const glm::dvec2 t = glm::dot(w, w) * u + glm::dot(u, u) * w;
  const double l = glm::length(t);
  return l > 0.0 ? t / l : glm::normalize(c - a);
}

} // namespace

BoundaryCurve2::BoundaryCurve2(const Mesh2& mesh) {
  const std::size_t n = mesh.n_vertices();
  point_.resize(n);
  for (auto v : mesh.vertices())
    point_[static_cast<std::size_t>(v.idx())] = pos2(mesh, v);
  edgeFrom_.assign(n, -1);
  std::vector<std::int32_t> halfedgeEdge(mesh.n_halfedges(), -1);
  for (auto h : mesh.halfedges())
    if (mesh.is_boundary(h)) {
      // OpenMesh's boundary halfedges run clockwise around the domain; their
      // opposites (the faces' side) run with the loop's interior on the left.
      const auto o = mesh.opposite_halfedge_handle(h);
      const auto a = static_cast<std::uint32_t>(mesh.from_vertex_handle(o).idx());
      const auto b = static_cast<std::uint32_t>(mesh.to_vertex_handle(o).idx());
      halfedgeEdge[static_cast<std::size_t>(o.idx())] = static_cast<std::int32_t>(edge_.size());
      edgeFrom_[a] = static_cast<std::int32_t>(edge_.size());
      edge_.push_back({a, b});
    }
  next_.assign(edge_.size(), -1);
  prev_.assign(edge_.size(), -1);
  for (std::size_t e = 0; e < edge_.size(); ++e) {
    const std::int32_t f = edgeFrom_[edge_[e][1]];
    next_[e] = f;
    if (f >= 0)
      prev_[static_cast<std::size_t>(f)] = static_cast<std::int32_t>(e);
  }
  tangent_.assign(n, glm::dvec2(0.0));
  for (std::size_t e = 0; e < edge_.size(); ++e) {
    const std::int32_t p = prev_[e];
    if (p < 0)
      continue;
    const std::uint32_t v = edge_[e][0];
    tangent_[v] =
        circleTangent(point_[edge_[static_cast<std::size_t>(p)][0]], point_[v], point_[edge_[e][1]]);
  }
  placeIndex_.assign(n, -1);
}

bool BoundaryCurve2::smoothAt(std::uint32_t v, double featureDeg) const {
  if (v >= edgeFrom_.size() || edgeFrom_[v] < 0)
    return false;
  const auto e = static_cast<std::size_t>(edgeFrom_[v]);
  if (prev_[e] < 0)
    return false;
  const glm::dvec2 a = point_[edge_[static_cast<std::size_t>(prev_[e])][0]], b = point_[v],
                   c = point_[edge_[e][1]];
  const glm::dvec2 u = glm::normalize(b - a), w = glm::normalize(c - b);
  const double cross = u.x * w.y - u.y * w.x;
  if (cross == 0.0)
    return false; // straight (the line slide's case, decided exactly there)
  return glm::dot(u, w) > std::cos(featureDeg * 3.14159265358979323846 / 180.0);
}

void BoundaryCurve2::track(std::uint32_t v) {
  placeIndex_[v] = static_cast<std::int32_t>(place_.size());
  place_.push_back({static_cast<std::uint32_t>(edgeFrom_[v]), 0.0});
}

BoundaryCurve2::Place BoundaryCurve2::closest(std::uint32_t from, const glm::dvec2& q) const {
  Place best{from, 0.0};
  double bestDistance = std::numeric_limits<double>::infinity();
  auto consider = [&](std::int32_t e) {
    if (e < 0)
      return;
    const auto& ab = edge_[static_cast<std::size_t>(e)];
    const glm::dvec2 a = point_[ab[0]], d = point_[ab[1]] - a;
    const double t = std::clamp(glm::dot(q - a, d) / glm::dot(d, d), 0.0, 1.0);
    const glm::dvec2 c = a + t * d;
    const double dist = glm::dot(c - q, c - q);
    if (dist < bestDistance) {
      bestDistance = dist;
      best = {static_cast<std::uint32_t>(e), t};
    }
  };
  consider(static_cast<std::int32_t>(from));
  for (int step = 0; step < 64; ++step) { // walk along the loop while closer
    const std::uint32_t current = best.edge;
    consider(prev_[current]);
    consider(next_[current]);
    if (best.edge == current)
      break;
  }
  return best;
}

glm::dvec2 BoundaryCurve2::curvePoint(const Place& at) const {
  const auto& ab = edge_[at.edge];
  const glm::dvec2 a = point_[ab[0]], b = point_[ab[1]];
  const double len = glm::length(b - a), t = at.t, t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * a + (t3 - 2 * t2 + t) * len * tangent_[ab[0]] + (-2 * t3 + 3 * t2) * b +
         (t3 - t2) * len * tangent_[ab[1]];
}

glm::dvec2 BoundaryCurve2::curveTangent(const Place& at) const {
  const auto& ab = edge_[at.edge];
  const glm::dvec2 a = point_[ab[0]], b = point_[ab[1]];
  const double len = glm::length(b - a), t = at.t, t2 = t * t;
  const glm::dvec2 d = (6 * t2 - 6 * t) * a + (3 * t2 - 4 * t + 1) * len * tangent_[ab[0]] +
                       (-6 * t2 + 6 * t) * b + (3 * t2 - 2 * t) * len * tangent_[ab[1]];
  const double l = glm::length(d);
  return l > 0.0 ? d / l : glm::normalize(b - a);
}

glm::dvec2 BoundaryCurve2::lift(std::uint32_t v, const glm::dvec2& q) const {
  return curvePoint(closest(place_[static_cast<std::size_t>(placeIndex_[v])].edge, q));
}

void BoundaryCurve2::settle(std::uint32_t v, const glm::dvec2& p) {
  Place& at = place_[static_cast<std::size_t>(placeIndex_[v])];
  at = closest(at.edge, p);
}

glm::dvec2 BoundaryCurve2::tangent(std::uint32_t v) const {
  return curveTangent(place_[static_cast<std::size_t>(placeIndex_[v])]);
}

} // namespace vdt
