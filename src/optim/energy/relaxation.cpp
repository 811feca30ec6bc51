#include "optim/energy/relaxation.h"

#include "core/exact/predicates.h"
#include "optim/energy/convex_polyhedron.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace vdt {
namespace {

double cross2(const glm::dvec2& a, const glm::dvec2& b) {
  return a.x * b.y - a.y * b.x;
}

// Signed area of (a, b, c), positive counter-clockwise.
double area(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return 0.5 * cross2(b - a, c - a);
}

// Signed volume in vdt's orientation: positive when orient3d(a, b, c, d) > 0,
// i.e. det[a-d, b-d, c-d] / 6.
double volume(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  return glm::dot(a - d, glm::cross(b - d, c - d)) / 6.0;
}

double sign(double x) {
  return x > 0.0 ? 1.0 : x < 0.0 ? -1.0 : 0.0;
}

// Σ w·x / Σ w, or `fallback` when the weights sum to nothing.
template <class Vec> struct WeightedMean {
  Vec sum{0.0};
  double weight = 0.0;
  void add(double w, const Vec& x) {
    sum += w * x;
    weight += w;
  }
  Vec value(const Vec& fallback) const { return weight > 0.0 ? sum / weight : fallback; }
};

} // namespace

glm::dvec2 circumcentre(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  const glm::dvec2 ba = b - a, ca = c - a;
  const double d = 2.0 * cross2(ba, ca);
  const double b2 = glm::dot(ba, ba), c2 = glm::dot(ca, ca);
  return a + glm::dvec2(ca.y * b2 - ba.y * c2, ba.x * c2 - ca.x * b2) / d;
}

glm::dvec3 circumcentre(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 ba = b - a, ca = c - a, n = glm::cross(ba, ca);
  return a + (glm::dot(ba, ba) * glm::cross(ca, n) + glm::dot(ca, ca) * glm::cross(n, ba)) /
                 (2.0 * glm::dot(n, n));
}

glm::dvec3 circumcentre(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  const glm::dvec3 ba = b - a, ca = c - a, da = d - a;
  const double det = glm::dot(ba, glm::cross(ca, da));
  return a + (glm::dot(ba, ba) * glm::cross(ca, da) + glm::dot(ca, ca) * glm::cross(da, ba) +
              glm::dot(da, da) * glm::cross(ba, ca)) /
                 (2.0 * det);
}

namespace {

// Directed edge a→b of a triangle has no twin b→a: it is on the boundary
// (the hull or a hole), with the domain on its left.
bool boundaryEdge(const TriangleSoup& soup, std::uint32_t a, std::uint32_t b) {
  for (std::uint32_t i = soup.incStart[b]; i < soup.incStart[b + 1]; ++i) {
    const auto& t = soup.tris[soup.incCorner[i] / 3];
    if (t[(soup.incCorner[i] % 3 + 1) % 3] == a)
      return false;
  }
  return true;
}

// The boundary edges near interior vertex v: those of its triangles and
// those at its neighbours on the boundary, which its Voronoi cell can reach
// past.
std::vector<std::array<std::uint32_t, 2>> nearbyBoundary(const TriangleSoup& soup, std::uint32_t v) {
  std::vector<std::array<std::uint32_t, 2>> edges;
  for (std::uint32_t i = soup.incStart[v]; i < soup.incStart[v + 1]; ++i) {
    const auto& t = soup.tris[soup.incCorner[i] / 3];
    const std::uint32_t k = soup.incCorner[i] % 3;
    const std::uint32_t a = t[(k + 1) % 3];
    if (!soup.fixed[a])
      continue;
    for (std::uint32_t j = soup.incStart[a]; j < soup.incStart[a + 1]; ++j) {
      const auto& u = soup.tris[soup.incCorner[j] / 3];
      const std::uint32_t c = soup.incCorner[j] % 3;
      const std::uint32_t next = u[(c + 1) % 3], prev = u[(c + 2) % 3];
      if (soup.fixed[next] && boundaryEdge(soup, a, next))
        edges.push_back({a, next});
      if (soup.fixed[prev] && boundaryEdge(soup, prev, a))
        edges.push_back({prev, a});
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

// The centroid of v's Voronoi cell clipped to the domain near the boundary
// edges given: the cell (its incident triangles' circumcentres in angular
// order about v, a convex polygon around v in a Delaunay mesh) cut by the
// half-plane left of each edge (Sutherland-Hodgman), so that a cell that
// reaches past the boundary no longer pulls its vertex onto it.
glm::dvec2 clippedCellCentroid(const TriangleSoup& soup, std::span<const glm::dvec2> pos, std::uint32_t v,
                               std::span<const std::array<std::uint32_t, 2>> boundary) {
  const glm::dvec2 p = pos[v];
  std::vector<glm::dvec2> cell;
  for (std::uint32_t i = soup.incStart[v]; i < soup.incStart[v + 1]; ++i) {
    const auto& t = soup.tris[soup.incCorner[i] / 3];
    const std::uint32_t k = soup.incCorner[i] % 3;
    cell.push_back(circumcentre(p, pos[t[(k + 1) % 3]], pos[t[(k + 2) % 3]]));
  }
  std::sort(cell.begin(), cell.end(), [&](const glm::dvec2& a, const glm::dvec2& b) {
    return std::atan2(a.y - p.y, a.x - p.x) < std::atan2(b.y - p.y, b.x - p.x);
  });
  for (const auto& [ia, ib] : boundary) {
    const glm::dvec2 a = pos[ia], b = pos[ib];
    auto side = [&](const glm::dvec2& x) { return cross2(b - a, x - a); }; // > 0: the domain's side
    std::vector<glm::dvec2> kept;
    for (std::size_t i = 0; i < cell.size(); ++i) {
      const glm::dvec2 x = cell[i], y = cell[(i + 1) % cell.size()];
      const double sx = side(x), sy = side(y);
      if (sx >= 0.0)
        kept.push_back(x);
      if ((sx >= 0.0) != (sy >= 0.0))
        kept.push_back(x + (sx / (sx - sy)) * (y - x));
    }
    cell = std::move(kept);
  }
  WeightedMean<glm::dvec2> mean;
  for (std::size_t i = 0; i < cell.size(); ++i) {
    const glm::dvec2 x = cell[i], y = cell[(i + 1) % cell.size()];
    const double w = area(p, x, y);
    mean.add(w, (p + x + y) / 3.0);
  }
  return mean.value(p);
}

} // namespace

glm::dvec2 relaxationTarget2(Relaxation relaxation, const TriangleSoup& soup, std::span<const glm::dvec2> pos,
                             std::uint32_t v) {
  if (relaxation == Relaxation::Cvt) {
    const auto boundary = nearbyBoundary(soup, v);
    if (!boundary.empty())
      return clippedCellCentroid(soup, pos, v, boundary);
  }
  WeightedMean<glm::dvec2> mean;
  const glm::dvec2 p = pos[v];
  for (std::uint32_t i = soup.incStart[v]; i < soup.incStart[v + 1]; ++i) {
    const auto& t = soup.tris[soup.incCorner[i] / 3];
    const std::uint32_t k = soup.incCorner[i] % 3;
    // The triangle from v, counter-clockwise: (v, a, b).
    const glm::dvec2 a = pos[t[(k + 1) % 3]], b = pos[t[(k + 2) % 3]];
    const glm::dvec2 c = circumcentre(p, a, b);
    if (relaxation == Relaxation::Odt) {
      mean.add(area(p, a, b), c);
      continue;
    }
    // The Voronoi cell's two chambers in this triangle: (v, mid(va), c) and
    // (v, c, mid(vb)), each signed as the chain it stands for.
    const std::array<std::array<glm::dvec2, 2>, 2> chains{{{a, b}, {b, a}}};
    for (const auto& [x, y] : chains) {
      const glm::dvec2 m = 0.5 * (p + x);
      const double w = area(p, m, c) * sign(area(p, x, y));
      mean.add(w, (p + m + c) / 3.0);
    }
  }
  return mean.value(p);
}

namespace {

// The inner side of a boundary facet's plane: dot(n, x - a) >= 0.
struct InnerSide {
  glm::dvec3 a, n;
  InnerSide(std::span<const glm::dvec3> pos, const BoundaryFacet& f) : a(pos[f.face[0]]) {
    n = glm::cross(pos[f.face[1]] - a, pos[f.face[2]] - a);
    if (glm::dot(n, pos[f.opposite] - a) < 0.0)
      n = -n;
  }
  double of(const glm::dvec3& x) const { return glm::dot(n, x - a); }
};

// Whether v's cell reaches past the plane of a facet that has v inside: a
// circumcentre of its tets (the cell's vertices) strictly outside.
bool cellReachesPast(const TetSoup& soup, std::span<const glm::dvec3> pos, std::uint32_t v,
                     std::span<const BoundaryFacet> boundary) {
  std::vector<InnerSide> planes;
  for (const BoundaryFacet& f : boundary)
    if (const InnerSide s(pos, f); s.of(pos[v]) > 0.0)
      planes.push_back(s);
  for (std::uint32_t i = soup.incStart[v]; i < soup.incStart[v + 1]; ++i) {
    const auto& t = soup.tets[soup.incCorner[i] / 4];
    const glm::dvec3 c = circumcentre(pos[t[0]], pos[t[1]], pos[t[2]], pos[t[3]]);
    for (const InnerSide& s : planes)
      if (s.of(c) < 0.0)
        return true;
  }
  return false;
}

} // namespace

glm::dvec3 clippedCellCentroid3(const TetSoup& soup, std::span<const glm::dvec3> pos, std::uint32_t v,
                                std::span<const BoundaryFacet> boundary) {
  const glm::dvec3 p = pos[v];
  // A box holding every circumcentre of v's tets: the cell's vertices in a
  // Delaunay mesh, so the box cuts nothing off it.
  glm::dvec3 lo = p, hi = p;
  for (std::uint32_t i = soup.incStart[v]; i < soup.incStart[v + 1]; ++i) {
    const auto& t = soup.tets[soup.incCorner[i] / 4];
    const glm::dvec3 c = circumcentre(pos[t[0]], pos[t[1]], pos[t[2]], pos[t[3]]);
    lo = glm::min(lo, c);
    hi = glm::max(hi, c);
  }
  const glm::dvec3 margin = 0.01 * (hi - lo) + 1e-9 * (glm::abs(p) + 1.0);
  ConvexPolyhedron cell = ConvexPolyhedron::box(lo - margin, hi + margin);
  for (std::uint32_t w : neighbours3(soup, v)) { // nearer to v than to w
    const glm::dvec3 n = pos[w] - p;
    cell.clip(n, glm::dot(n, 0.5 * (p + pos[w])));
  }
  for (const BoundaryFacet& f : boundary) {
    // A plane with v on its outer side (a facet past a reflex edge of a
    // non-convex domain) would cut away v's own surroundings: skipped.
    if (const InnerSide s(pos, f); s.of(p) > 0.0)
      cell.clip(-s.n, -glm::dot(s.n, s.a)); // dot(-n, x) <= dot(-n, a)
  }
  return cell.centroid(p);
}

glm::dvec3 relaxationTarget3(Relaxation relaxation, const TetSoup& soup, std::span<const glm::dvec3> pos,
                             std::uint32_t v, std::span<const char> onBoundary) {
  if (relaxation == Relaxation::Cvt) {
    // Clipped only where the cell reaches past the boundary: elsewhere the
    // chamber sum, unchanged.
    const auto boundary = nearbyBoundary3(soup, v, onBoundary);
    if (!boundary.empty() && cellReachesPast(soup, pos, v, boundary))
      return clippedCellCentroid3(soup, pos, v, boundary);
  }
  WeightedMean<glm::dvec3> mean;
  const glm::dvec3 p = pos[v];
  for (std::uint32_t i = soup.incStart[v]; i < soup.incStart[v + 1]; ++i) {
    const auto& t = soup.tets[soup.incCorner[i] / 4];
    const std::uint32_t k = soup.incCorner[i] % 4;
    std::array<glm::dvec3, 3> o; // the other three vertices
    for (std::uint32_t j = 0, n = 0; j < 4; ++j)
      if (j != k)
        o[n++] = pos[t[j]];
    const glm::dvec3 q[4] = {pos[t[0]], pos[t[1]], pos[t[2]], pos[t[3]]};
    const glm::dvec3 c = circumcentre(q[0], q[1], q[2], q[3]);
    if (relaxation == Relaxation::Odt) {
      mean.add(volume(q[0], q[1], q[2], q[3]), c);
      continue;
    }
    // The six chambers v ⊂ edge (v, x) ⊂ face (v, x, y) ⊂ tet, each the tet
    // (v, mid(vx), circumcentre(vxy), c) signed as (v, x, y, z).
    for (int xi = 0; xi < 3; ++xi)
      for (int yi = 0; yi < 3; ++yi) {
        if (yi == xi)
          continue;
        const glm::dvec3 &x = o[xi], &y = o[yi], &z = o[3 - xi - yi];
        const glm::dvec3 m = 0.5 * (p + x), f = circumcentre(p, x, y);
        const double w = volume(p, m, f, c) * sign(volume(p, x, y, z));
        mean.add(w, 0.25 * (p + m + f + c));
      }
  }
  return mean.value(p);
}

namespace {

// The damped move of dampedMove2/3 over simplices of N vertices; positive(s,
// q) says whether simplex s is positive at positions q.
template <std::size_t N, class Vec, class Simplices, class Positive>
double dampedMove(const Simplices& simplices, std::vector<Vec>& pos, std::span<const std::uint32_t> interior,
                  std::span<const Vec> target, Positive&& positive) {
  const std::size_t n = pos.size();
  std::vector<double> fraction(n, 0.0);
  for (std::uint32_t v : interior)
    fraction[v] = 1.0;
  std::vector<Vec> trial = pos;
  std::vector<std::size_t> slot(n, 0);
  for (std::size_t i = 0; i < interior.size(); ++i)
    slot[interior[i]] = i;
  std::vector<char> halve(n, 0);
  // Ends: after 20 halvings a vertex still in a bad simplex stops moving,
  // and with every fraction 0 the mesh is the valid one it was.
  for (int round = 0;; ++round) {
    for (std::uint32_t v : interior)
      trial[v] = pos[v] + fraction[v] * (target[slot[v]] - pos[v]);
    bool all = true;
    std::fill(halve.begin(), halve.end(), 0);
    for (const auto& s : simplices) {
      if (positive(s, trial))
        continue;
      all = false;
      for (std::size_t k = 0; k < N; ++k)
        halve[s[k]] = 1;
    }
    if (all)
      break;
    for (std::uint32_t v : interior)
      if (halve[v])
        fraction[v] = round >= 20 ? 0.0 : 0.5 * fraction[v];
  }
  double largest = 0.0;
  for (std::uint32_t v : interior) {
    largest = std::max(largest, glm::length(trial[v] - pos[v]));
    pos[v] = trial[v];
  }
  return largest;
}

} // namespace

double dampedMove2(const TriangleSoup& soup, std::vector<glm::dvec2>& pos,
                   std::span<const std::uint32_t> interior, std::span<const glm::dvec2> target,
                   const Acceptable2& acceptable) {
  return dampedMove<3>(soup.tris, pos, interior, target,
                       [&](const auto& t, const std::vector<glm::dvec2>& q) {
                         return predicates::orient2d(q[t[0]], q[t[1]], q[t[2]]) > 0 &&
                                (!acceptable || acceptable({q[t[0]], q[t[1]], q[t[2]]}));
                       });
}

double dampedMove3(const TetSoup& soup, std::vector<glm::dvec3>& pos, std::span<const std::uint32_t> interior,
                   std::span<const glm::dvec3> target, const Acceptable3& acceptable) {
  return dampedMove<4>(soup.tets, pos, interior, target,
                       [&](const auto& t, const std::vector<glm::dvec3>& q) {
                         return predicates::orient3d(q[t[0]], q[t[1]], q[t[2]], q[t[3]]) > 0 &&
                                (!acceptable || acceptable({q[t[0]], q[t[1]], q[t[2]], q[t[3]]}));
                       });
}

} // namespace vdt
