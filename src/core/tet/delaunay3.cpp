#include "core/tet/delaunay3.h"

#include "core/base/background_prefault.h"
#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/exact/predicates_sos.h"
#include "core/points/merge_duplicates.h"
#include "core/points/spatial_sort.h"
#include "core/tet/delaunay3_quickhull.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace vdt {
namespace {

using glm::dvec3;
using predicates::orient3d;

int infiniteSlot(const std::array<VertexId, 4>& v) {
  for (int i = 0; i < 4; ++i)
    if (v[i] == kInfinite)
      return i;
  return -1;
}

// A small xorshift generator: the walk only needs a cheap, reproducible
// choice of the first face tested.
std::uint32_t nextRandom(std::uint32_t& state) {
  state ^= state << 13;
  state ^= state >> 17;
  state ^= state << 5;
  return state;
}

// Exhaustive location, the fallback when a walk runs longer than the complex
// has tets (it cannot on a Delaunay complex; it can on one that a caller has
// left temporarily non-Delaunay).
TetId locateByScan(const TetComplex& m, const dvec3& q) {
  const auto& P = m.points();
  for (TetId t = 0; t < m.tetSlots(); ++t) {
    if (!m.isLive(t) || m.isGhost(t))
      continue;
    const auto& tv = m.tetVertices(t);
    bool inside = true;
    for (int i = 0; i < 4 && inside; ++i) {
      const auto& f = kFaceVertex[i];
      inside = orient3d(P[tv[f[0]]], P[tv[f[1]]], P[tv[f[2]]], q) >= 0;
    }
    if (inside)
      return t;
  }
  for (TetId t = 0; t < m.tetSlots(); ++t) {
    if (!m.isLive(t))
      continue;
    const auto& tv = m.tetVertices(t);
    const int inf = infiniteSlot(tv);
    if (inf < 0)
      continue;
    const auto& f = kFaceVertex[inf];
    if (orient3d(P[tv[f[0]]], P[tv[f[1]]], P[tv[f[2]]], q) > 0)
      return t;
  }
  throw std::logic_error(
      "locatePoint: no tet contains the point; the complex is not a triangulation of a convex set");
}

TetId anyLiveTet(const TetComplex& m) {
  for (TetId t = 0; t < m.tetSlots(); ++t)
    if (m.isLive(t))
      return t;
  throw std::logic_error("locatePoint: the complex has no tets");
}

// Remembering stochastic visibility walk (Devillers, Pion & Teillaud): cross
// a face that separates the tet from q, never the one just entered through,
// starting the face scan at a random face so that no direction is favoured.
// On a (perturbed) Delaunay complex the walk visits each tet at most once.
TetId walk(const TetComplex& m, const dvec3& q, TetId t, std::uint32_t& rng, std::size_t& steps) {
  const auto& P = m.points();
  if (t >= m.tetSlots() || !m.isLive(t))
    t = anyLiveTet(m);
  const std::size_t limit = m.tetSlots() + 16;
  TetId prev = kNoTet;
  for (std::size_t n = 0;; ++n) {
    if (n > limit)
      return locateByScan(m, q);
    ++steps;
    const auto& tv = m.tetVertices(t);
    const int inf = infiniteSlot(tv);
    if (inf >= 0) {
      // A ghost contains q when q is strictly beyond its hull face;
      // otherwise continue in the finite tet behind that face.
      const auto& f = kFaceVertex[inf];
      if (orient3d(P[tv[f[0]]], P[tv[f[1]]], P[tv[f[2]]], q) > 0)
        return t;
      prev = t;
      t = m.tetNeighbors(t)[inf];
      continue;
    }
    const int first = static_cast<int>(nextRandom(rng) & 3u);
    TetId next = kNoTet;
    for (int k = 0; k < 4; ++k) {
      const int i = (first + k) & 3;
      const TetId nb = m.tetNeighbors(t)[i];
      if (nb == prev)
        continue; // q is on our side of the face we came through
      const auto& f = kFaceVertex[i];
      if (orient3d(P[tv[f[0]]], P[tv[f[1]]], P[tv[f[2]]], q) < 0) {
        next = nb;
        break;
      }
    }
    if (next == kNoTet)
      return t; // q is in the closed tet
    prev = t;
    t = next;
  }
}

// Scratch of the Bowyer–Watson insertion, kept between insertions so that
// the steady state allocates nothing.
struct InsertScratch {
  // Per-tet stamps: mark[t] == stamp means "in the cavity", stamp + 1 "tested,
  // not in conflict". Advancing the stamp by 2 clears all marks at once.
  std::vector<std::uint32_t> mark;
  std::uint32_t stamp = 0;

  struct BoundaryFace {
    std::array<VertexId, 4> vertices; // the new tet: the cavity tet with its vertex `face` replaced by v
    TetId outside;                    // the tet beyond the face, kept
    std::int8_t face;                 // face index in the cavity tet (= in the new tet)
    std::int8_t outsideFace;          // face index in `outside`
  };
  std::vector<TetId> cavity;
  std::vector<BoundaryFace> boundary;
  std::vector<TetId> created;
  std::vector<VertexId> oldHull; // finite vertices of removed ghosts

  // Open-addressing table keyed by an edge of the cavity boundary: the new
  // faces through v are matched by that edge. Entries are live when their
  // stamp is current, so the table is never cleared.
  struct EdgeSlot {
    std::uint64_t key;
    std::uint32_t stamp;
    TetId tet;
    int face;
  };
  std::vector<EdgeSlot> edges;
  std::uint32_t edgeStamp = 0;
  std::uint32_t rng = 0x9e3779b9u;

  void beginMarks(std::size_t slots) {
    if (mark.size() < slots)
      mark.resize(std::max(slots, mark.size() * 2), 0u);
    if (stamp >= 0xfffffff0u) {
      std::fill(mark.begin(), mark.end(), 0u);
      stamp = 0;
    }
    stamp += 2;
  }

  void beginEdges(std::size_t faces) {
    const std::size_t want = std::bit_ceil(std::max<std::size_t>(64, faces * 4));
    if (edges.size() < want) {
      edges.assign(want, EdgeSlot{0, 0, kNoTet, 0});
      edgeStamp = 0;
    }
    if (edgeStamp == 0xffffffffu) {
      for (auto& e : edges)
        e.stamp = 0;
      edgeStamp = 0;
    }
    ++edgeStamp;
  }

  // Returns the entry for the key, inserting (tet, face) if it was absent;
  // `found` tells which.
  EdgeSlot& edgeSlot(VertexId a, VertexId b, bool& found) {
    if (a > b)
      std::swap(a, b);
    const std::uint64_t key = (std::uint64_t{a} << 32) | b;
    const std::size_t maskBits = edges.size() - 1;
    std::size_t h = static_cast<std::size_t>((key * 0x9e3779b97f4a7c15ull) >> 32) & maskBits;
    for (;; h = (h + 1) & maskBits) {
      EdgeSlot& e = edges[h];
      if (e.stamp != edgeStamp) {
        e.stamp = edgeStamp;
        e.key = key;
        found = false;
        return e;
      }
      if (e.key == key) {
        found = true;
        return e;
      }
    }
  }
};

class Inserter {
public:
  Inserter(TetComplex& mesh, InsertScratch& s, Delaunay3Stats& stats) : m_(mesh), s_(s), stats_(stats) {}

  // Bowyer–Watson insertion of vertex v; returns a new tet incident to v, or
  // kNoTet when v coincides with an existing vertex.
  // Returns a tet of v's star, or kNoTet when v equals a vertex already in
  // the complex (then *equal, when given, is that vertex): the walk ends in
  // a tet of that vertex, since q is on no hull face's far side.
  TetId insert(VertexId v, TetId hint, bool maintainHullFlags, VertexId* equal = nullptr) {
    const dvec3 q = m_.point(v);
    const TetId start = walk(m_, q, hint, s_.rng, stats_.walkSteps);
    if (!m_.isGhost(start))
      for (VertexId w : m_.tetVertices(start))
        if (m_.point(w) == q) {
          if (equal != nullptr)
            *equal = w;
          return kNoTet;
        }

    // The cavity: tets in conflict with q, grown from the located tet (in
    // conflict: q is in its closed tet but no vertex of it, hence strictly
    // inside its circumsphere; or q is strictly beyond a ghost's hull face).
    s_.beginMarks(m_.tetSlots());
    const std::uint32_t inCavity = s_.stamp, outside = s_.stamp + 1;
    s_.cavity.clear();
    s_.boundary.clear();
    s_.cavity.push_back(start);
    s_.mark[start] = inCavity;
    for (std::size_t k = 0; k < s_.cavity.size(); ++k) {
      const TetId t = s_.cavity[k];
      for (int i = 0; i < 4; ++i) {
        const TetId n = m_.tetNeighbors(t)[i];
        if (s_.mark[n] == inCavity)
          continue;
        if (s_.mark[n] != outside) {
          if (inConflict(n, q)) {
            s_.mark[n] = inCavity;
            s_.cavity.push_back(n);
            continue;
          }
          s_.mark[n] = outside;
        }
        InsertScratch::BoundaryFace b;
        b.vertices = m_.tetVertices(t);
        b.vertices[i] = v;
        b.outside = n;
        b.face = static_cast<std::int8_t>(i);
        b.outsideFace = static_cast<std::int8_t>(m_.neighborIndex(n, t));
        s_.boundary.push_back(b);
      }
    }
    stats_.cavityTets += s_.cavity.size();

    bool hullChanged = false;
    if (maintainHullFlags) {
      s_.oldHull.clear();
      for (TetId t : s_.cavity) {
        if (!m_.isGhost(t))
          continue;
        hullChanged = true;
        for (VertexId w : m_.tetVertices(t))
          if (w != kInfinite)
            s_.oldHull.push_back(w);
      }
    }

    // Replace the cavity by the star of v: one new tet per boundary face,
    // in the freed slots first.
    for (TetId t : s_.cavity)
      m_.freeTet(t);
    s_.created.clear();
    s_.beginEdges(s_.boundary.size());
    for (const auto& b : s_.boundary) {
      const TetId t = m_.allocateTet(b.vertices);
      s_.created.push_back(t);
      m_.link(t, b.face, b.outside, b.outsideFace);
#ifndef NDEBUG
      if (infiniteSlot(b.vertices) < 0) {
        const auto& P = m_.points();
        assert(orient3d(P[b.vertices[0]], P[b.vertices[1]], P[b.vertices[2]], P[b.vertices[3]]) > 0);
      }
#endif
      // Face k (k != face) of the new tet holds v and the boundary edge made
      // of the two vertices other than k and v: its neighbour is the new tet
      // on the other boundary face through that edge.
      for (int k = 0; k < 4; ++k) {
        if (k == b.face)
          continue;
        VertexId e[2];
        int ne = 0;
        for (int j = 0; j < 4; ++j)
          if (j != k && j != b.face)
            e[ne++] = b.vertices[j];
        bool found = false;
        InsertScratch::EdgeSlot& slot = s_.edgeSlot(e[0], e[1], found);
        if (found) {
          m_.link(t, k, slot.tet, slot.face);
        } else {
          slot.tet = t;
          slot.face = k;
        }
      }
    }

    if (maintainHullFlags)
      updateHullFlags(v, hullChanged);
    return s_.created.front();
  }

private:
  bool inConflict(TetId t, const dvec3& q) {
    const auto& P = m_.points();
    const auto& tv = m_.tetVertices(t);
    const int inf = infiniteSlot(tv);
    if (inf < 0) {
      bool tie = false;
      const int s = predicates::insphereSoS(P[tv[0]], P[tv[1]], P[tv[2]], P[tv[3]], q, &tie);
      stats_.degenerateTies += tie ? 1 : 0;
      return s > 0;
    }
    const auto& f = kFaceVertex[inf];
    const dvec3 &a = P[tv[f[0]]], &b = P[tv[f[1]]], &c = P[tv[f[2]]];
    const int o = orient3d(a, b, c, q);
    if (o != 0)
      return o > 0;
    // q is in the plane of the hull face: decided by abc's circumcircle.
    ++stats_.degenerateTies;
    return predicates::ghostConflictSoS(a, b, c, P[m_.mirrorVertex(t, inf)], q) > 0;
  }

  // Only the vertices of removed ghosts can have left the hull, and only v
  // can have joined it. Without a removed ghost v is inside the hull, and
  // its on-hull flag is clear already (a vertex outside the triangulation is
  // never on the hull).
  void updateHullFlags(VertexId v, bool hullChanged) {
    if (!hullChanged)
      return;
    s_.oldHull.push_back(v);
    m_.refreshHullFlags(s_.oldHull);
  }

  TetComplex& m_;
  InsertScratch& s_;
  Delaunay3Stats& stats_;
};

bool collinear(const dvec3& a, const dvec3& b, const dvec3& c) {
  // Three points are collinear iff their projections on the three
  // coordinate planes all are.
  using predicates::orient2d;
  return orient2d({a.x, a.y}, {b.x, b.y}, {c.x, c.y}) == 0 &&
         orient2d({a.y, a.z}, {b.y, b.z}, {c.y, c.z}) == 0 &&
         orient2d({a.z, a.x}, {b.z, b.x}, {c.z, c.x}) == 0;
}

} // namespace

TetId locatePoint(const TetComplex& mesh, const glm::dvec3& q, TetId hint, std::size_t* steps) {
  std::uint32_t rng = 0x2545f491u;
  std::size_t n = 0;
  const TetId t = walk(mesh, q, hint, rng, n);
  if (steps)
    *steps += n;
  return t;
}

TetId insertVertex(TetComplex& mesh, VertexId v, TetId hint) {
  thread_local InsertScratch scratch;
  Delaunay3Stats stats;
  Inserter inserter(mesh, scratch, stats);
  return inserter.insert(v, hint, true);
}

Delaunay3Result delaunay3(std::span<const glm::dvec3> input, Delaunay3Method method, std::uint64_t seed) {
  Delaunay3Result result;
  Delaunay3Stats& stats = result.stats;
  stats.inputPoints = input.size();
  for (std::size_t i = 0; i < input.size(); ++i)
    if (!std::isfinite(input[i].x) || !std::isfinite(input[i].y) || !std::isfinite(input[i].z))
      throw InputError("point " + std::to_string(i + 1) + " has a coordinate that is not a finite number");
  if (input.size() >= kInfinite)
    throw InputError("too many points (" + std::to_string(input.size()) + ") for 32-bit vertex ids");

  // Duplicates are found by the insertion itself (the walk ends on the equal
  // vertex) instead of by sorting the input first; only the errors and the
  // QuickHull path count distinct points.
  const auto distinctCount = [&] { return mergeDuplicates(input).points.size(); };
  const auto tooFew = [](std::size_t n) {
    return InputError("need at least 4 distinct points to tetrahedralise, got " + std::to_string(n));
  };
  if (input.size() < 4)
    throw tooFew(distinctCount());

  if (method == Delaunay3Method::QuickHull) {
    MergedPoints<glm::dvec3> merged = mergeDuplicates(input);
    if (merged.points.size() < 4)
      throw tooFew(merged.points.size());
    stats.duplicates = merged.duplicates;
    result.vertexOfInput = std::move(merged.indexOf);
    Delaunay3Stats hullStats;
    result.mesh = quickhullDelaunay3(merged.points, &hullStats);
    stats.walkSteps = hullStats.walkSteps;
    stats.cavityTets = hullStats.cavityTets;
    stats.degenerateTies = hullStats.degenerateTies;
    result.mesh.markHullVertices();
    return result;
  }

  std::vector<std::uint32_t> order = brioHilbertOrder3(input, seed);
  // The first tet: the first point, the first point unlike it, the first
  // point not collinear with them, the first point not coplanar with those
  // three. The points skipped are inserted later like any other.
  const dvec3& a = input[order[0]];
  if (!bringForward(order, 1, [&](std::uint32_t i) { return input[i] != a; }))
    throw tooFew(1);
  const dvec3& b = input[order[1]];
  if (!bringForward(order, 2, [&](std::uint32_t i) { return !collinear(a, b, input[i]); })) {
    const std::size_t n = distinctCount();
    throw n < 4 ? tooFew(n) : InputError("all " + std::to_string(n) + " distinct points are collinear");
  }
  const dvec3& c = input[order[2]];
  if (!bringForward(order, 3, [&](std::uint32_t i) { return orient3d(a, b, c, input[i]) != 0; })) {
    const std::size_t n = distinctCount();
    throw n < 4 ? tooFew(n) : InputError("all " + std::to_string(n) + " distinct points are coplanar");
  }

  // Build on the points renumbered in insertion order, so that vertices
  // close in space are close in memory (the Hilbert order's locality then
  // reaches the point reads of the predicates), and map the ids back after.
  const std::size_t n = input.size();
  std::vector<glm::dvec3> ranked(n);
  for (std::size_t k = 0; k < n; ++k)
    ranked[k] = input[order[k]];
  std::array<VertexId, 4> first{0, 1, 2, 3};
  if (orient3d(ranked[0], ranked[1], ranked[2], ranked[3]) < 0)
    std::swap(first[0], first[1]);
  TetComplex& mesh = result.mesh;
  mesh = TetComplex::fromTets(std::move(ranked), std::span(&first, 1));
  // A Delaunay tetrahedralisation of uniform points has about 6.8 tets per
  // vertex; reserving that avoids the doubling growth of the tet arrays.
  mesh.reserveTets(n * 7 + 64);
  BackgroundPrefault prefault;
  mesh.prefaultReservedTets(prefault);

  InsertScratch scratch;
  scratch.cavity.reserve(64);
  scratch.boundary.reserve(128);
  scratch.created.reserve(128);
  Inserter inserter(mesh, scratch, stats);
  std::vector<std::array<std::uint32_t, 2>> duplicates; // (rank, rank of the equal vertex)
  TetId last = 0;
  for (std::size_t k = 4; k < n; ++k) {
    VertexId equal = kNoVertex;
    const TetId t = inserter.insert(static_cast<VertexId>(k), last, false, &equal);
    if (t != kNoTet)
      last = t;
    else
      duplicates.push_back({static_cast<std::uint32_t>(k), equal});
  }

  static_assert(InsertionNumbering<glm::dvec3>::kNone == kNoVertex, "a dropped vertex is kNoVertex");
  InsertionNumbering<glm::dvec3> numbering = numberInserted(input, order, duplicates);
  stats.duplicates = numbering.merged.duplicates;
  result.vertexOfInput = std::move(numbering.merged.indexOf);
  mesh.renumberVertices(numbering.vertexOfRank, std::move(numbering.merged.points));
  mesh.markHullVertices();
  return result;
}

} // namespace vdt
