// QuickHull on the lifted points, the thesis' Algorithm 1, step by step:
//  1. initial simplex: four extreme, non-coplanar points and the infinite
//     point (one finite tet, four ghosts);
//  2. outside sets: every other point joins the set of one facet it sees;
//  3. loop while a facet has a non-empty outside set: take its farthest
//     point p, find the visible set (BFS from that facet), the horizon
//     ridges around it, replace the visible set by p joined to each ridge,
//     and hand the orphaned outside points to the new facets they see.
// Facets are the complex's tets (ghosts are the facets through the infinite
// point), so the lower hull is the Delaunay complex as soon as the loop ends.
#include "core/tet/delaunay3_quickhull.h"

#include "core/base/background_prefault.h"
#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/exact/predicates_sos.h"
#include "core/points/spatial_sort.h"
#include "core/tet/delaunay3_quickhull_detail.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace vdt {
namespace {

using predicates::orient3d;

// The height of a point above a facet's hyperplane in the lift, up to a
// positive factor per facet: only compared within one outside set, to pick
// the farthest point. height(q) = g·(q − base) + c·|q − base|².
//  - finite tet: the power of q with respect to the circumsphere (r² − |q − o|²),
//    the vertical gap below the lifted facet;
//  - ghost: the distance beyond the hull face (coplanar visible points get 0).
struct HeightFunction {
  glm::dvec3 g{0.0};
  double c = 0.0;
  VertexId base = 0;
};

// A face of the visible set whose other side is not visible: p joined to it
// is a new facet. `verts` is the visible facet (freed before the new facets
// are made), `face` the local index of the ridge in it.
struct HorizonRidge {
  std::array<VertexId, 4> verts;
  TetId outside;
  int face;
  int outsideFace;
};

// A point of a deleted facet's outside set, with the range of new facets
// built on that facet's own horizon ridges (empty for a facet deep inside
// the visible set): where the search for its new facet starts.
struct Orphan {
  VertexId q;
  std::uint32_t begin, end;
};

bool collinear(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& q) {
  // The cross product (b − a) × (q − a) vanishes iff all three coordinate
  // projections are degenerate.
  using predicates::orient2d;
  return orient2d({a.x, a.y}, {b.x, b.y}, {q.x, q.y}) == 0 &&
         orient2d({a.y, a.z}, {b.y, b.z}, {q.y, q.z}) == 0 &&
         orient2d({a.z, a.x}, {b.z, b.x}, {q.z, q.x}) == 0;
}

class QuickHull {
public:
  QuickHull(TetComplex& mesh, Delaunay3Stats& stats, QuickHullCounters& counters)
      : mesh_(mesh), stats_(stats), counters_(counters), pts_(mesh.points()) {
    const std::size_t slots = mesh.tetCapacity();
    head_.reserve(slots);
    farthest_.reserve(slots);
    farHeight_.reserve(slots);
    height_.reserve(slots);
    mark_.reserve(slots);
    visible_.reserve(slots);
  }

  void run(std::span<const VertexId> distinct) {
    const std::array<VertexId, 4> s = initialSimplex(distinct);
    buildSimplex(s);
    partitionInitial(distinct, s);
    // Main loop: while some facet has a non-empty outside set, add its
    // farthest point. Stale entries (facets deleted since, or emptied) are
    // skipped; a reused slot may appear twice, which is harmless.
    while (!pending_.empty()) {
      const TetId t = pending_.back();
      pending_.pop_back();
      if (!mesh_.isLive(t) || head_[t] == kNoVertex)
        continue;
      addPoint(t, farthest_[t]);
    }
  }

private:
  const glm::dvec3& P(VertexId v) const { return pts_[v]; }

  // --- Visibility (exact) ------------------------------------------------
  // The lifted q sees a finite facet iff q is inside its circumsphere, and a
  // facet through the infinite point iff q is beyond its hull face (or on
  // its plane inside the circumcircle). Both perturbed: never a tie.
  bool sees(TetId t, VertexId q) {
    ++counters_.visibilityTests;
    const auto& v = mesh_.tetVertices(t);
    const int k = mesh_.infiniteIndex(t);
    if (k < 0) {
      bool tie = false;
      const int s = predicates::insphereSoS(P(v[0]), P(v[1]), P(v[2]), P(v[3]), P(q), &tie);
      stats_.degenerateTies += tie ? 1 : 0;
      return s > 0;
    }
    const int* f = kFaceVertex[k];
    const glm::dvec3& a = P(v[f[0]]);
    const glm::dvec3& b = P(v[f[1]]);
    const glm::dvec3& c = P(v[f[2]]);
    const int o = orient3d(a, b, c, P(q));
    if (o != 0)
      return o > 0;
    ++stats_.degenerateTies; // q is in the plane of the hull face
    return predicates::ghostConflictSoS(a, b, c, P(mesh_.mirrorVertex(t, k)), P(q)) > 0;
  }

  // --- Outside sets --------------------------------------------------------
  void computeHeightFunction(TetId t) {
    const auto& v = mesh_.tetVertices(t);
    HeightFunction& h = height_[t];
    const int k = mesh_.infiniteIndex(t);
    if (k < 0) {
      const glm::dvec3 a = P(v[0]);
      const glm::dvec3 u = P(v[1]) - a, w = P(v[2]) - a, z = P(v[3]) - a;
      const glm::dvec3 o = (glm::dot(u, u) * glm::cross(w, z) + glm::dot(w, w) * glm::cross(z, u) +
                            glm::dot(z, z) * glm::cross(u, w)) /
                           (2.0 * glm::dot(u, glm::cross(w, z)));
      h.base = v[0];
      const bool finite = std::isfinite(o.x) && std::isfinite(o.y) && std::isfinite(o.z);
      h.g = finite ? 2.0 * o : glm::dvec3(0.0);
      h.c = finite ? -1.0 : 0.0;
    } else {
      const int* f = kFaceVertex[k];
      const glm::dvec3 a = P(v[f[0]]);
      h.base = v[f[0]];
      // orient3d(a, b, c, q) = (a − q)·((b − a) × (c − a)): positive beyond.
      h.g = -glm::cross(P(v[f[1]]) - a, P(v[f[2]]) - a);
      h.c = 0.0;
    }
  }

  double heightAbove(TetId t, VertexId q) const {
    const HeightFunction& h = height_[t];
    const glm::dvec3 d = P(q) - P(h.base);
    return glm::dot(h.g, d) + h.c * glm::dot(d, d);
  }

  void addToOutsideSet(TetId t, VertexId q) {
    if (head_[t] == kNoVertex) {
      computeHeightFunction(t);
      next_[q] = kNoVertex;
      head_[t] = q;
      farthest_[t] = q;
      farHeight_[t] = heightAbove(t, q);
      pending_.push_back(t);
      return;
    }
    next_[q] = head_[t];
    head_[t] = q;
    const double h = heightAbove(t, q);
    if (h > farHeight_[t]) {
      farHeight_[t] = h;
      farthest_[t] = q;
    }
  }

  TetId newFacet(const std::array<VertexId, 4>& v) {
    const TetId t = mesh_.allocateTet(v);
    if (t >= head_.size()) {
      const std::size_t n = mesh_.tetSlots();
      head_.resize(n, kNoVertex);
      farthest_.resize(n, kNoVertex);
      farHeight_.resize(n, 0.0);
      height_.resize(n);
      mark_.resize(n, 0);
      visible_.resize(n, 0);
    }
    head_[t] = kNoVertex;
    ++counters_.facetsCreated;
    return t;
  }

  // --- Initial simplex -----------------------------------------------------
  // Extreme points, so the first outside sets are balanced: the
  // lexicographically least and greatest points (extreme in x), the point
  // farthest from their line, the point farthest from that plane. Distances
  // are floating-point guesses; the choice is then confirmed exactly, with
  // an exact scan as the fallback.
  std::array<VertexId, 4> initialSimplex(std::span<const VertexId> ids) const {
    auto lexLess = [&](VertexId x, VertexId y) { return predicates::lexicographicLess(P(x), P(y)); };
    const VertexId a = *std::min_element(ids.begin(), ids.end(), lexLess);
    const VertexId b = *std::max_element(ids.begin(), ids.end(), lexLess);
    const glm::dvec3 ab = P(b) - P(a);

    VertexId c = kNoVertex;
    double best = -1.0;
    for (VertexId q : ids) {
      const glm::dvec3 x = glm::cross(ab, P(q) - P(a));
      const double d = glm::dot(x, x);
      if (d > best)
        best = d, c = q;
    }
    if (collinear(P(a), P(b), P(c))) {
      c = kNoVertex;
      for (VertexId q : ids)
        if (!collinear(P(a), P(b), P(q))) {
          c = q;
          break;
        }
      if (c == kNoVertex)
        throw InputError("cannot tetrahedralise: all points are collinear");
    }

    const glm::dvec3 n = glm::cross(ab, P(c) - P(a));
    VertexId d = kNoVertex;
    best = -1.0;
    for (VertexId q : ids) {
      const double h = std::abs(glm::dot(n, P(q) - P(a)));
      if (h > best)
        best = h, d = q;
    }
    if (orient3d(P(a), P(b), P(c), P(d)) == 0) {
      d = kNoVertex;
      for (VertexId q : ids)
        if (orient3d(P(a), P(b), P(c), P(q)) != 0) {
          d = q;
          break;
        }
      if (d == kNoVertex)
        throw InputError("cannot tetrahedralise: all points are coplanar");
    }
    if (orient3d(P(a), P(b), P(c), P(d)) < 0)
      return {b, a, c, d};
    return {a, b, c, d};
  }

  // One positive finite tet and a ghost on each of its faces: the lifted
  // simplex closed by the point at w = +∞.
  void buildSimplex(const std::array<VertexId, 4>& s) {
    const TetId t0 = newFacet(s);
    std::array<TetId, 4> ghost{};
    for (int i = 0; i < 4; ++i) {
      const VertexId f0 = s[kFaceVertex[i][0]], f1 = s[kFaceVertex[i][1]], f2 = s[kFaceVertex[i][2]];
      // (f1, f0, f2, ∞): the face reversed, so it is counter-clockwise seen
      // from beyond the hull face (tet_complex.h).
      ghost[i] = newFacet({f1, f0, f2, kInfinite});
      mesh_.link(ghost[i], 3, t0, i);
    }
    // Ghost faces 0..2 hold ∞ and an edge of the simplex: pair them up.
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 3; ++j) {
        if (mesh_.tetNeighbors(ghost[i])[j] != kNoTet)
          continue;
        const auto& gv = mesh_.tetVertices(ghost[i]);
        const VertexId x = gv[(j + 1) % 3], y = gv[(j + 2) % 3];
        for (int k = i + 1; k < 4; ++k)
          for (int l = 0; l < 3; ++l) {
            const auto& hv = mesh_.tetVertices(ghost[k]);
            const VertexId u = hv[(l + 1) % 3], w = hv[(l + 2) % 3];
            if ((u == x && w == y) || (u == y && w == x))
              mesh_.link(ghost[i], j, ghost[k], l);
          }
      }
  }

  // Every other point goes to the outside set of the first facet it sees.
  void partitionInitial(std::span<const VertexId> ids, const std::array<VertexId, 4>& s) {
    std::array<TetId, 5> facets{};
    for (TetId t = 0; t < 5; ++t)
      facets[t] = t;
    for (VertexId q : ids) {
      if (q == s[0] || q == s[1] || q == s[2] || q == s[3])
        continue;
      bool placed = false;
      for (TetId t : facets) {
        ++counters_.partitionTests;
        if (sees(t, q)) {
          addToOutsideSet(t, q);
          placed = true;
          break;
        }
      }
      if (!placed)
        placeByScan(q);
    }
  }

  // Only reached if the partition lemma fails (see QuickHullCounters).
  void placeByScan(VertexId q) {
    ++counters_.fallbackScans;
    for (TetId t = 0; t < mesh_.tetSlots(); ++t)
      if (mesh_.isLive(t) && sees(t, q)) {
        addToOutsideSet(t, q);
        return;
      }
    // A lifted point inside the hull: impossible for distinct points, which
    // all lie on the (perturbed) paraboloid.
    throw std::logic_error("quickhull: point " + std::to_string(q) + " sees no facet of the hull");
  }

  // --- One step of the loop ------------------------------------------------
  void addPoint(TetId t0, VertexId p) {
    ++counters_.processedPoints;

    // Visible set: breadth-first from t0 over the neighbours p sees. The
    // visible facets of a convex hull are connected, so this finds all.
    ++stamp_;
    cavity_.clear();
    horizon_.clear();
    ranges_.clear();
    cavity_.push_back(t0);
    mark_[t0] = stamp_;
    visible_[t0] = 1;
    for (std::size_t k = 0; k < cavity_.size(); ++k) {
      const TetId t = cavity_[k];
      const auto begin = static_cast<std::uint32_t>(horizon_.size());
      for (int i = 0; i < 4; ++i) {
        const TetId n = mesh_.tetNeighbors(t)[i];
        if (mark_[n] != stamp_) {
          mark_[n] = stamp_;
          visible_[n] = sees(n, p) ? 1 : 0;
          if (visible_[n])
            cavity_.push_back(n);
        }
        // Horizon ridge: between a visible and a non-visible facet.
        if (!visible_[n])
          horizon_.push_back({mesh_.tetVertices(t), n, i, mesh_.neighborIndex(n, t)});
      }
      ranges_.push_back({begin, static_cast<std::uint32_t>(horizon_.size())});
    }
    stats_.cavityTets += cavity_.size();
    counters_.largestVisibleSet = std::max(counters_.largestVisibleSet, cavity_.size());

    // The outside sets of the visible facets lose their facet.
    orphans_.clear();
    for (std::size_t k = 0; k < cavity_.size(); ++k) {
      const TetId t = cavity_[k];
      for (VertexId q = head_[t]; q != kNoVertex; q = next_[q])
        if (q != p)
          orphans_.push_back({q, ranges_[k].first, ranges_[k].second});
      head_[t] = kNoVertex;
      mesh_.freeTet(t);
    }

    // New facets: p joined to each horizon ridge (a ghost where the ridge
    // holds ∞). p takes the place of the visible facet's opposite vertex,
    // which keeps the orientation.
    newTets_.clear();
    for (const HorizonRidge& h : horizon_) {
      std::array<VertexId, 4> v = h.verts;
      v[h.face] = p;
      const TetId t = newFacet(v);
      mesh_.link(t, h.face, h.outside, h.outsideFace);
      newTets_.push_back(t);
    }
    linkNewFacets(p);
    lastPlaced_ = newTets_.front();

    // Reassign the orphans: each sees a new facet or is inside the hull.
    counters_.reassignments += orphans_.size();
    for (const Orphan& o : orphans_) {
      if (!placeAmongNew(o, p))
        placeByScan(o.q);
    }
  }

  // The new facets form a star around p. An orphan usually sees the new
  // facet whose cone from p holds it (if it lies in that tet, it is inside
  // its circumsphere), so walk the star towards it by orient3d, cheaper than
  // insphere, and test that facet first; then the others, in order.
  bool placeAmongNew(const Orphan& o, VertexId p) {
    const TetId start = o.begin < o.end ? newTets_[o.begin] : lastPlaced_;
    const TetId guess = walkStar(start, p, o.q);
    ++counters_.partitionTests;
    if (sees(guess, o.q)) {
      addToOutsideSet(guess, o.q);
      lastPlaced_ = guess;
      return true;
    }
    for (TetId t : newTets_) {
      if (t == guess)
        continue;
      ++counters_.partitionTests;
      if (sees(t, o.q)) {
        addToOutsideSet(t, o.q);
        lastPlaced_ = t;
        return true;
      }
    }
    return false;
  }

  // Visibility walk over the faces through p, stopping at the finite new
  // tet whose cone holds q, at a ghost, or after a few steps (only a guess).
  TetId walkStar(TetId t, VertexId p, VertexId q) {
    for (int step = 0; step < 32; ++step) {
      const auto& v = mesh_.tetVertices(t);
      if (mesh_.isGhost(t))
        return t;
      const int ip = mesh_.indexOf(t, p);
      int exit = -1;
      for (int j = 0; j < 4 && exit < 0; ++j) {
        if (j == ip)
          continue;
        std::array<glm::dvec3, 4> x{P(v[0]), P(v[1]), P(v[2]), P(v[3])};
        x[j] = P(q);
        ++counters_.walkOrientTests;
        if (orient3d(x[0], x[1], x[2], x[3]) < 0)
          exit = j;
      }
      if (exit < 0)
        return t;
      t = mesh_.tetNeighbors(t)[exit];
    }
    return t;
  }

  // The new facets meet each other across faces through p: face j of a new
  // facet holds p and the ridge's edge without local vertex j. Matched by
  // that edge in a small open-addressing table, reused across steps.
  void linkNewFacets(VertexId p) {
    std::size_t want = 16;
    while (want < newTets_.size() * 6)
      want *= 2;
    if (edgeTable_.size() < want) {
      edgeTable_.assign(want, EdgeEntry{});
      tableStamp_ = 0;
    }
    ++tableStamp_;
    // Only the first `want` entries: a table sized for the largest visible
    // set so far would spread a small step's probes over cold memory.
    const std::size_t mask = want - 1;
    std::size_t unmatched = 0;
    for (TetId t : newTets_) {
      const auto& v = mesh_.tetVertices(t);
      const int ip = mesh_.indexOf(t, p);
      for (int j = 0; j < 4; ++j) {
        if (j == ip)
          continue;
        VertexId x = kNoVertex, y = kNoVertex;
        for (int m = 0; m < 4; ++m) {
          if (m == ip || m == j)
            continue;
          (x == kNoVertex ? x : y) = v[m];
        }
        if (x > y)
          std::swap(x, y);
        const std::uint64_t key = (std::uint64_t{x} << 32) | y;
        std::size_t slot = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 32) & mask;
        for (;; slot = (slot + 1) & mask) {
          EdgeEntry& e = edgeTable_[slot];
          if (e.stamp != tableStamp_) {
            e = {key, t, j, tableStamp_};
            ++unmatched;
            break;
          }
          if (e.key == key && e.tet != kNoTet) {
            mesh_.link(t, j, e.tet, e.face);
            e.tet = kNoTet; // each ridge edge is shared by exactly two new facets
            --unmatched;
            break;
          }
        }
      }
    }
    if (unmatched != 0)
      throw std::logic_error("quickhull: the new facets do not close up around the horizon");
  }

  struct EdgeEntry {
    std::uint64_t key = 0;
    TetId tet = kNoTet;
    int face = 0;
    std::uint32_t stamp = 0;
  };

  TetComplex& mesh_;
  Delaunay3Stats& stats_;
  QuickHullCounters& counters_;
  const std::vector<glm::dvec3>& pts_;

  // Per tet slot: the outside set (a list threaded through next_), its
  // farthest point, and the BFS marks.
  std::vector<VertexId> head_, farthest_;
  std::vector<double> farHeight_;
  std::vector<HeightFunction> height_;
  std::vector<std::uint32_t> mark_;
  std::vector<std::uint8_t> visible_;
  std::uint32_t stamp_ = 0;
  // Per vertex: the next point of the same outside set.
  std::vector<VertexId> next_ = std::vector<VertexId>(pts_.size(), kNoVertex);

  std::vector<TetId> pending_; // facets whose outside set became non-empty
  std::vector<TetId> cavity_;  // the visible set
  std::vector<HorizonRidge> horizon_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ranges_; // horizon range per visible facet
  std::vector<Orphan> orphans_;
  std::vector<TetId> newTets_;
  std::vector<EdgeEntry> edgeTable_;
  std::uint32_t tableStamp_ = 0;
  TetId lastPlaced_ = 0;
};

// The distinct points in Hilbert order, first occurrence of each kept.
// QuickHull touches facets and points all over the set; numbering the points
// along a space-filling curve makes neighbouring facets share cache lines
// (about 4x faster at 10^6 points). Sorting by (Hilbert cell, coordinates)
// also puts equal points next to each other, which finds the duplicates.
std::vector<VertexId> distinctInHilbertOrder(std::span<const glm::dvec3> points, std::size_t& duplicates) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    const glm::dvec3& p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InputError("point " + std::to_string(i) + " has a non-finite coordinate");
  }
  const std::size_t n = points.size();
  glm::dvec3 lo(0.0), hi(0.0);
  if (n > 0)
    lo = hi = points[0];
  for (const auto& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  constexpr int kOrder = 21; // 2^21 cells per axis: a 63-bit index
  const double cells = double(1u << kOrder) - 1.0;
  const double span = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  const double scale = span > 0 && std::isfinite(span) ? cells / span : 0.0;
  auto cell = [&](double x, double l) {
    return static_cast<std::uint32_t>(std::clamp((x - l) * scale, 0.0, cells));
  };
  std::vector<std::uint64_t> key(n);
  for (std::size_t i = 0; i < n; ++i)
    key[i] = hilbertIndex3(cell(points[i].x, lo.x), cell(points[i].y, lo.y), cell(points[i].z, lo.z), kOrder);

  std::vector<VertexId> order(n);
  std::iota(order.begin(), order.end(), VertexId{0});
  std::sort(order.begin(), order.end(), [&](VertexId a, VertexId b) {
    if (key[a] != key[b])
      return key[a] < key[b];
    if (points[a] != points[b])
      return predicates::lexicographicLess(points[a], points[b]);
    return a < b;
  });
  std::vector<VertexId> ids;
  ids.reserve(n);
  for (std::size_t k = 0; k < n; ++k)
    if (k == 0 || points[order[k]] != points[order[k - 1]])
      ids.push_back(order[k]);
  duplicates = n - ids.size();
  return ids;
}

} // namespace

TetComplex quickhullDelaunay3(std::span<const glm::dvec3> points, Delaunay3Stats* stats,
                              QuickHullCounters* counters) {
  if (points.size() >= kInfinite)
    throw InputError("too many points: " + std::to_string(points.size()));
  Delaunay3Stats localStats;
  QuickHullCounters localCounters;
  Delaunay3Stats& st = stats ? *stats : localStats;
  QuickHullCounters& ct = counters ? *counters : localCounters;
  st.inputPoints = points.size();

  std::size_t duplicates = 0;
  const std::vector<VertexId> original = distinctInHilbertOrder(points, duplicates);
  st.duplicates = duplicates;
  if (original.size() < 4)
    throw InputError("cannot tetrahedralise " + std::to_string(original.size()) +
                     " distinct points: at least 4 are needed");

  // Build over the distinct points renumbered in Hilbert order, then give
  // the vertices back their input ids. The perturbation ranks points by
  // coordinates, not ids, so the numbering cannot change the tets.
  const std::size_t m = original.size();
  std::vector<glm::dvec3> distinct(m);
  for (std::size_t i = 0; i < m; ++i)
    distinct[i] = points[original[i]];
  TetComplex mesh(std::move(distinct));
  // About 6.7 tets per point for random points, plus the ghosts.
  mesh.reserveTets(m * 7 + 16);
  BackgroundPrefault prefault;
  mesh.prefaultReservedTets(prefault);
  std::vector<VertexId> ids(m);
  std::iota(ids.begin(), ids.end(), VertexId{0});

  QuickHull hull(mesh, st, ct);
  hull.run(ids);
  st.walkSteps += ct.partitionTests;

  mesh.compact();
  mesh.renumberVertices(original, std::vector<glm::dvec3>(points.begin(), points.end()));
  mesh.markHullVertices();
  return mesh;
}

TetComplex quickhullDelaunay3(std::span<const glm::dvec3> points, Delaunay3Stats* stats) {
  return quickhullDelaunay3(points, stats, nullptr);
}

} // namespace vdt
