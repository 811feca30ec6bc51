#include "optim/scheme/boundary_surface3.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

namespace vdt {
namespace {

// Closest point of triangle abc to p, as barycentric coordinates (Ericson,
// Real-Time Collision Detection, 5.1.5).
glm::dvec3 closestOnTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                             const glm::dvec3& c) {
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0)
    return {1.0, 0.0, 0.0};
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3)
    return {0.0, 1.0, 0.0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return {1.0 - v, v, 0.0};
  }
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6)
    return {0.0, 0.0, 1.0};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return {1.0 - w, 0.0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0.0, 1.0 - w, w};
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return {1.0 - v - w, v, w};
}

} // namespace

BoundarySurface3::BoundarySurface3(const TetComplex& mesh) : point_(mesh.points()) {
  const std::size_t n = point_.size();
  for (TetId t = 0; t < mesh.tetSlots(); ++t) {
    if (!mesh.isLive(t) || !mesh.isGhost(t))
      continue;
    const int inf = mesh.infiniteIndex(t);
    std::array<VertexId, 3> f{};
    int k = 0;
    for (int i = 0; i < 4; ++i)
      if (i != inf)
        f[std::size_t(k++)] = mesh.tetVertices(t)[i];
    // Outward: away from the finite tet across the face.
    const TetId inside = mesh.tetNeighbors(t)[inf];
    VertexId apex = kNoVertex;
    for (VertexId w : mesh.tetVertices(inside))
      if (w != f[0] && w != f[1] && w != f[2])
        apex = w;
    glm::dvec3 nrm = glm::cross(point_[f[1]] - point_[f[0]], point_[f[2]] - point_[f[0]]);
    if (apex != kNoVertex && glm::dot(nrm, point_[apex] - point_[f[0]]) > 0.0) {
      std::swap(f[1], f[2]);
      nrm = -nrm;
    }
    face_.push_back(f);
    const double len = glm::length(nrm);
    faceNormal_.push_back(len > 0.0 ? nrm / len : glm::dvec3(0.0));
  }
  // Vertex normals by Max's weights (1999): each face's e1 × e2 over
  // |e1|²·|e2|² for the two edges at the vertex, exact for points on a
  // sphere (area weights are off by the faces' unevenness, which the
  // patches would carry into the lifted positions).
  normal_.assign(n, glm::dvec3(0.0));
  std::vector<std::uint32_t> count(n + 1, 0);
  for (std::size_t i = 0; i < face_.size(); ++i) {
    const auto& f = face_[i];
    for (int k = 0; k < 3; ++k) {
      const VertexId v = f[std::size_t(k)];
      const glm::dvec3 e1 = point_[f[std::size_t((k + 1) % 3)]] - point_[v];
      const glm::dvec3 e2 = point_[f[std::size_t((k + 2) % 3)]] - point_[v];
      const double w = glm::dot(e1, e1) * glm::dot(e2, e2);
      if (w > 0.0)
        normal_[v] += glm::cross(e1, e2) / w;
      ++count[v + 1];
    }
  }
  for (auto& nv : normal_)
    if (const double l = glm::length(nv); l > 0.0)
      nv /= l;
  faceStart_.assign(n + 1, 0);
  for (std::size_t v = 0; v < n; ++v)
    faceStart_[v + 1] = faceStart_[v] + count[v + 1];
  faceOf_.assign(faceStart_[n], 0);
  std::vector<std::uint32_t> fill(faceStart_.begin(), faceStart_.end() - 1);
  for (std::size_t i = 0; i < face_.size(); ++i)
    for (VertexId v : face_[i])
      faceOf_[fill[v]++] = static_cast<std::uint32_t>(i);
  placeIndex_.assign(n, -1);
}

bool BoundarySurface3::smoothAt(VertexId v, double featureDeg) const {
  if (v + 1 >= faceStart_.size() || faceStart_[v + 1] - faceStart_[v] < 3)
    return false;
  const double cosLimit = std::cos(featureDeg * 3.14159265358979323846 / 180.0);
  // Each edge (v, w) of the fan: exactly two faces, normals within the limit.
  for (std::uint32_t i = faceStart_[v]; i < faceStart_[v + 1]; ++i)
    for (VertexId w : face_[faceOf_[i]]) {
      if (w == v)
        continue;
      int across = 0;
      std::uint32_t other = 0;
      for (std::uint32_t j = faceStart_[v]; j < faceStart_[v + 1]; ++j) {
        if (j == i)
          continue;
        const auto& g = face_[faceOf_[j]];
        if (std::find(g.begin(), g.end(), w) != g.end()) {
          ++across;
          other = faceOf_[j];
        }
      }
      if (across != 1 || glm::dot(faceNormal_[faceOf_[i]], faceNormal_[other]) < cosLimit)
        return false;
    }
  return true;
}

void BoundarySurface3::track(VertexId v) {
  Place p;
  p.face = faceOf_[faceStart_[v]];
  const auto& f = face_[p.face];
  p.bary = {f[0] == v ? 1.0 : 0.0, f[1] == v ? 1.0 : 0.0, f[2] == v ? 1.0 : 0.0};
  placeIndex_[v] = static_cast<std::int32_t>(place_.size());
  place_.push_back(p);
}

BoundarySurface3::Place BoundarySurface3::closest(std::uint32_t from, const glm::dvec3& q) const {
  Place best{from, {}};
  double bestDistance = std::numeric_limits<double>::infinity();
  auto consider = [&](std::uint32_t f) {
    const auto& t = face_[f];
    const glm::dvec3 b = closestOnTriangle(q, point_[t[0]], point_[t[1]], point_[t[2]]);
    const glm::dvec3 c = b.x * point_[t[0]] + b.y * point_[t[1]] + b.z * point_[t[2]];
    const double d = glm::dot(c - q, c - q);
    if (d < bestDistance) {
      bestDistance = d;
      best = {f, b};
    }
  };
  consider(from);
  // Walk: the faces around the current one's corners, while one is closer.
  for (int step = 0; step < 64; ++step) {
    const std::uint32_t current = best.face;
    for (VertexId v : face_[current])
      for (std::uint32_t i = faceStart_[v]; i < faceStart_[v + 1]; ++i)
        consider(faceOf_[i]);
    if (best.face == current)
      break;
  }
  return best;
}

glm::dvec3 BoundarySurface3::patchPoint(const Place& at) const {
  // The PN triangle of the face (Vlachos et al. 2001).
  const auto& f = face_[at.face];
  const glm::dvec3 &p1 = point_[f[0]], &p2 = point_[f[1]], &p3 = point_[f[2]];
  const glm::dvec3 &n1 = normal_[f[0]], &n2 = normal_[f[1]], &n3 = normal_[f[2]];
  auto edgePoint = [](const glm::dvec3& pi, const glm::dvec3& pj, const glm::dvec3& ni) {
    return (2.0 * pi + pj - glm::dot(pj - pi, ni) * ni) / 3.0;
  };
  const glm::dvec3 b210 = edgePoint(p1, p2, n1), b120 = edgePoint(p2, p1, n2);
  const glm::dvec3 b021 = edgePoint(p2, p3, n2), b012 = edgePoint(p3, p2, n3);
  const glm::dvec3 b102 = edgePoint(p3, p1, n3), b201 = edgePoint(p1, p3, n1);
  const glm::dvec3 e = (b210 + b120 + b021 + b012 + b102 + b201) / 6.0;
  const glm::dvec3 b111 = e + (e - (p1 + p2 + p3) / 3.0) / 2.0;
  const double u = at.bary.x, v = at.bary.y, w = at.bary.z;
  return p1 * (u * u * u) + p2 * (v * v * v) + p3 * (w * w * w) + b210 * (3.0 * u * u * v) +
         b120 * (3.0 * u * v * v) + b201 * (3.0 * u * u * w) + b021 * (3.0 * v * v * w) +
         b102 * (3.0 * u * w * w) + b012 * (3.0 * v * w * w) + b111 * (6.0 * u * v * w);
}

glm::dvec3 BoundarySurface3::lift(VertexId v, const glm::dvec3& q) const {
  return patchPoint(closest(place_[static_cast<std::size_t>(placeIndex_[v])].face, q));
}

void BoundarySurface3::settle(VertexId v, const glm::dvec3& p) {
  Place& at = place_[static_cast<std::size_t>(placeIndex_[v])];
  at = closest(at.face, p);
}

glm::dvec3 BoundarySurface3::normal(VertexId v) const {
  const Place& at = place_[static_cast<std::size_t>(placeIndex_[v])];
  const auto& f = face_[at.face];
  const glm::dvec3 n = at.bary.x * normal_[f[0]] + at.bary.y * normal_[f[1]] + at.bary.z * normal_[f[2]];
  const double l = glm::length(n);
  return l > 0.0 ? n / l : faceNormal_[at.face];
}

} // namespace vdt
