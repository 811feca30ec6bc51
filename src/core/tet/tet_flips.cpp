#include "core/tet/tet_flips.h"

#include "core/exact/predicates.h"
#include "core/exact/predicates_sos.h"
#include "core/tet/tet_local_topology.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cstdint>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace vdt {

namespace {

using Tet = std::array<VertexId, 4>;
FaceKey faceKey(const Tet& v, int i) {
  return sortedFaceKey(v[kFaceVertex[i][0]], v[kFaceVertex[i][1]], v[kFaceVertex[i][2]]);
}

int orient(const TetComplex& mesh, const Tet& v) {
  const auto& p = mesh.points();
  return predicates::orient3d(p[v[0]], p[v[1]], p[v[2]], p[v[3]]);
}

// A flip rewrites at most 4 tets into at most 4, so the region's boundary has
// at most 8 faces (4-4): fixed-size buffers, no allocation per flip.
constexpr int kMaxFlipTets = 4;
constexpr int kMaxOuterFaces = 2 * kMaxFlipTets;

struct OuterFace {
  FaceKey key;
  TetId tet; // the tet outside the rewritten region
  int index; // its face on the region's boundary
};

// Replaces the tets `old` by `fresh` (positive vertex quadruples whose union
// is the same region): frees the old slots, allocates the new tets (which
// updates vertexTet: every vertex of the region is a vertex of some new tet),
// links the new tets to each other by matching faces and to the outside by
// the faces of the region's boundary, with the outside tets' back links.
// The caller has checked the configuration; here nothing can fail.
void replaceTets(TetComplex& mesh, std::span<const TetId> old, std::span<const Tet> fresh,
                 std::vector<TetId>* created) {
  assert(old.size() <= kMaxFlipTets && fresh.size() <= kMaxFlipTets);
  std::array<OuterFace, kMaxOuterFaces> outer;
  int outerCount = 0;
  for (TetId o : old)
    for (int j = 0; j < 4; ++j) {
      const TetId n = mesh.tetNeighbors(o)[j];
      if (std::find(old.begin(), old.end(), n) != old.end())
        continue;
      assert(outerCount < kMaxOuterFaces);
      outer[outerCount++] = {faceKey(mesh.tetVertices(o), j), n, mesh.neighborIndex(n, o)};
    }

  // Flips stay inside one region (the callers refuse others): the new tets
  // take its tag.
  const std::int32_t region = mesh.region(old[0]);
  for (TetId o : old)
    mesh.freeTet(o);
  std::array<TetId, kMaxFlipTets> id{};
  std::array<std::array<FaceKey, 4>, kMaxFlipTets> keys{};
  for (std::size_t k = 0; k < fresh.size(); ++k) {
    id[k] = mesh.allocateTet(fresh[k]);
    if (mesh.hasRegions())
      mesh.setRegion(id[k], region);
    for (int j = 0; j < 4; ++j)
      keys[k][j] = faceKey(fresh[k], j);
  }
  for (std::size_t k = 0; k < fresh.size(); ++k) {
    for (int j = 0; j < 4; ++j) {
      if (mesh.tetNeighbors(id[k])[j] != kNoTet)
        continue; // linked from the other side already
      bool linked = false;
      for (std::size_t m = k + 1; m < fresh.size() && !linked; ++m)
        for (int l = 0; l < 4; ++l)
          if (keys[m][l] == keys[k][j]) {
            mesh.link(id[k], j, id[m], l);
            linked = true;
            break;
          }
      for (int f = 0; f < outerCount && !linked; ++f)
        if (outer[f].key == keys[k][j]) {
          mesh.link(id[k], j, outer[f].tet, outer[f].index);
          linked = true;
        }
      assert(linked && "the new tets' boundary must equal the old region's");
    }
  }
  if (created != nullptr)
    for (std::size_t k = 0; k < fresh.size(); ++k)
      created->push_back(id[k]);
}

// The tets around edge (a, b) of tet t in rotational order: ring[k] =
// (a, b, link[k], link[k+1 mod degree]) up to orientation. Returns the degree,
// or -1 when it exceeds maxDegree or (a, b) is not an edge of t.
int edgeRing(const TetComplex& mesh, TetId t, VertexId a, VertexId b, int maxDegree, TetId* ring,
             VertexId* link) {
  if (a == b)
    return -1;
  const int ia = mesh.indexOf(t, a), ib = mesh.indexOf(t, b);
  if (ia < 0 || ib < 0)
    return -1;
  TetId cur = t;
  VertexId back = firstLinkVertex(mesh, t, a, b);
  for (int k = 0;; ++k) {
    if (k >= maxDegree)
      return -1;
    ring[k] = cur;
    link[k] = back;
    const EdgeStep step = stepAroundEdge(mesh, cur, a, b, back);
    if (step.next == t)
      return k + 1;
    back = step.front;
    cur = step.next;
  }
}

bool allFinite(const TetComplex& mesh, std::span<const TetId> tets) {
  for (TetId t : tets)
    if (!mesh.isFinite(t))
      return false;
  return true;
}

bool oneRegion(const TetComplex& mesh, std::span<const TetId> tets) {
  for (TetId t : tets)
    if (mesh.region(t) != mesh.region(tets[0]))
      return false;
  return true;
}

// (p, q, r, x) ordered to be positive, given s = orient3d(p, q, r, x) != 0.
Tet positiveTet(VertexId p, VertexId q, VertexId r, VertexId x, int s) {
  return s > 0 ? Tet{p, q, r, x} : Tet{q, p, r, x};
}

} // namespace

bool flip14(TetComplex& mesh, TetId t, VertexId v, std::vector<TetId>* created) {
  // Splitting a ghost would make v a hull vertex: not needed by the repair.
  if (t >= mesh.tetSlots() || !mesh.isFinite(t))
    return false;
  if (v >= mesh.vertexCount() || mesh.vertexTet(v) != kNoTet)
    return false;
  const Tet tv = mesh.tetVertices(t);
  std::array<Tet, 4> fresh;
  for (int i = 0; i < 4; ++i) {
    fresh[i] = tv;
    fresh[i][i] = v; // positive iff v is strictly on vertex i's side of face i
    if (orient(mesh, fresh[i]) <= 0)
      return false;
  }
  const std::array<TetId, 1> old{t};
  replaceTets(mesh, old, fresh, created);
  return true;
}

bool flip23(TetComplex& mesh, TetId t, int i, std::vector<TetId>* created) {
  // Ghost pairs (hull faces and faces through infinity) are refused: with the
  // hull vertices fixed the hull never needs flipping.
  if (t >= mesh.tetSlots() || i < 0 || i > 3 || !mesh.isFinite(t))
    return false;
  const TetId n = mesh.tetNeighbors(t)[i];
  if (!mesh.isFinite(n) || mesh.isInterface(t, i)) // an interface between regions stays
    return false;
  const Tet tv = mesh.tetVertices(t);
  const VertexId e = mesh.mirrorVertex(t, i);
  // Each new tet is t with one vertex of the shared face replaced by e: all
  // three are positive iff segment (apex of t, e) crosses the face's interior.
  std::array<Tet, 3> fresh;
  for (int m = 0; m < 3; ++m) {
    fresh[m] = tv;
    fresh[m][kFaceVertex[i][m]] = e;
    if (orient(mesh, fresh[m]) <= 0)
      return false;
  }
  const std::array<TetId, 2> old{t, n};
  replaceTets(mesh, old, fresh, created);
  return true;
}

bool flip32(TetComplex& mesh, TetId t, VertexId a, VertexId b, std::vector<TetId>* created) {
  if (t >= mesh.tetSlots() || !mesh.isFinite(t))
    return false;
  std::array<TetId, 3> ring;
  std::array<VertexId, 3> link;
  if (edgeRing(mesh, t, a, b, 3, ring.data(), link.data()) != 3)
    return false;
  // Edges on the hull have ghosts in their ring: refused, see flip23; so are
  // edges on an interface between regions.
  if (!allFinite(mesh, ring) || !oneRegion(mesh, ring))
    return false;
  const auto& p = mesh.points();
  // Around an interior edge of a valid complex the line ab passes inside the
  // link triangle, so the flip is possible iff a and b are on opposite sides.
  const int sa = predicates::orient3d(p[link[0]], p[link[1]], p[link[2]], p[a]);
  const int sb = predicates::orient3d(p[link[0]], p[link[1]], p[link[2]], p[b]);
  if (sa == 0 || sb == 0 || sa == sb)
    return false;
  const std::array<Tet, 2> fresh{positiveTet(link[0], link[1], link[2], a, sa),
                                 positiveTet(link[0], link[1], link[2], b, sb)};
  replaceTets(mesh, ring, fresh, created);
  return true;
}

bool flip44(TetComplex& mesh, TetId t, VertexId a, VertexId b, VertexId c, std::vector<TetId>* created) {
  if (t >= mesh.tetSlots() || !mesh.isFinite(t))
    return false;
  std::array<TetId, 4> ring;
  std::array<VertexId, 4> link;
  if (edgeRing(mesh, t, a, b, 4, ring.data(), link.data()) != 4)
    return false;
  if (!allFinite(mesh, ring) || !oneRegion(mesh, ring))
    return false;
  int ic = 0;
  while (ic < 4 && link[ic] != c)
    ++ic;
  if (ic == 4)
    return false;
  const VertexId p = link[ic], q = link[(ic + 2) % 4], r = link[(ic + 1) % 4], s = link[(ic + 3) % 4];
  const auto& pt = mesh.points();
  if (predicates::orient3d(pt[a], pt[b], pt[p], pt[q]) != 0)
    return false;
  // p and q are on opposite sides of line ab (the ring turns by pi from p to
  // q); the quadrilateral a-p-b-q is strictly convex iff a and b are also on
  // opposite sides of line pq, i.e. of the planes pqr and pqs.
  std::array<Tet, 4> fresh;
  int k = 0;
  for (VertexId w : {r, s}) {
    const int sa = predicates::orient3d(pt[p], pt[q], pt[w], pt[a]);
    const int sb = predicates::orient3d(pt[p], pt[q], pt[w], pt[b]);
    if (sa == 0 || sb == 0 || sa == sb)
      return false;
    fresh[k++] = positiveTet(p, q, w, a, sa);
    fresh[k++] = positiveTet(p, q, w, b, sb);
  }
  replaceTets(mesh, ring, fresh, created);
  return true;
}

bool isLocallyDelaunay(const TetComplex& mesh, TetId t, int i) {
  const TetId n = mesh.tetNeighbors(t)[i];
  const auto& tv = mesh.tetVertices(t);
  const VertexId e = mesh.tetVertices(n)[mesh.neighborIndex(n, t)];
  if (e == kInfinite)
    return true; // infinity lies outside every finite circumsphere
  const auto& p = mesh.points();
  const int k = mesh.infiniteIndex(t);
  if (k < 0)
    return mesh.isInterface(t, i) ||
           predicates::insphereSoS(p[tv[0]], p[tv[1]], p[tv[2]], p[tv[3]], p[e]) < 0;
  if (mesh.isDomain())
    return true; // a domain's boundary is a constraint, not a hull to keep Delaunay
  if (k == i)
    return true; // the inner apex is below its own hull face
  const auto& f = kFaceVertex[k];
  const VertexId inner = mesh.mirrorVertex(t, k);
  return predicates::ghostConflictSoS(p[tv[f[0]]], p[tv[f[1]]], p[tv[f[2]]], p[inner], p[e]) < 0;
}

namespace {

struct FaceRef {
  TetId tet;
  std::uint32_t index;
  bool operator<(const FaceRef& o) const { return tet != o.tet ? tet < o.tet : index < o.index; }
  bool operator==(const FaceRef& o) const = default;
};

// Whether face i of live tet t is illegal, for the full scan, which sees
// each face once (from the smaller tet id). The hot path reads the
// neighbour's vertex row only: the apex is its vertex not in t.
bool scanFaceIllegal(const TetComplex& mesh, TetId t, const Tet& tv, bool ghost, int i) {
  const TetId n = mesh.tetNeighbors(t)[i];
  if (n < t)
    return false;
  if (ghost)
    return !isLocallyDelaunay(mesh, t, i);
  const Tet& nv = mesh.tetVertices(n);
  VertexId e = kNoVertex;
  for (VertexId x : nv)
    if (x != tv[0] && x != tv[1] && x != tv[2] && x != tv[3])
      e = x;
  if (e == kInfinite)
    return false; // a hull face: infinity is outside every finite sphere
  const auto& p = mesh.points();
  return predicates::insphereSoS(p[tv[0]], p[tv[1]], p[tv[2]], p[tv[3]], p[e]) > 0;
}

// Appends the illegal faces to `out` in slot order. Parallel and read-only:
// on a mesh that is nearly Delaunay this scan is most of the repair's time.
// Returns false when cancelled.
// How many slots ahead the scan asks for its neighbours' rows.
constexpr std::size_t kScanPrefetch = 8;

bool scanIllegalFaces(const TetComplex& mesh, std::vector<FaceRef>& out, const std::atomic<bool>* cancel) {
  thread_local std::vector<std::uint8_t> scratch;
  // A plain reference: inside the worker lambda the thread_local's own name
  // would denote each worker thread's copy.
  std::vector<std::uint8_t>& illegal = scratch; // bit i: face i of the slot
  const std::size_t slots = mesh.tetSlots();
  illegal.assign(slots, 0);
  std::atomic<bool> stopped{false};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, slots, 4096), [&](const auto& r) {
    if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) {
      stopped.store(true, std::memory_order_relaxed);
      return;
    }
    for (std::size_t k = r.begin(); k != r.end(); ++k) {
      const TetId t = static_cast<TetId>(k);
      // The neighbours' vertex rows a few slots ahead: they lie anywhere in
      // the complex, and waiting for them was half of this scan's time.
      if (k + kScanPrefetch < slots)
        for (TetId n : mesh.tetNeighbors(static_cast<TetId>(k + kScanPrefetch)))
          if (n < slots)
            __builtin_prefetch(&mesh.tetVertices(n));
      const Tet& tv = mesh.tetVertices(t);
      if (tv[0] == kNoVertex)
        continue; // a free slot
      const bool ghost = tv[0] == kInfinite || tv[1] == kInfinite || tv[2] == kInfinite || tv[3] == kInfinite;
      std::uint8_t bits = 0;
      for (int i = 0; i < 4; ++i)
        if (scanFaceIllegal(mesh, t, tv, ghost, i))
          bits = static_cast<std::uint8_t>(bits | (1u << i));
      illegal[k] = bits;
    }
  });
  if (stopped.load())
    return false;
  for (std::size_t k = 0; k < slots; ++k)
    if (illegal[k] != 0)
      for (std::uint32_t i = 0; i < 4; ++i)
        if ((illegal[k] >> i) & 1u)
          out.push_back({static_cast<TetId>(k), i});
  return true;
}

// Flips face i of finite tet t (finite neighbour; illegal, in the repair) by the flip
// its configuration allows. With (a, b, c) the face, d the apex of t and e
// the neighbour's apex, the sign of t with face vertex m replaced by e tells
// on which side of the plane through d, e and the edge opposite m segment de
// passes: all positive, it crosses the face (2-3); one negative, it passes
// beyond that edge, removable if the edge has degree 3 (3-2); one zero, it
// meets the edge, removable if the edge has degree 4 (4-4).
// `apexes` receives d and e (the new edge of a 2-3 or a 4-4, the new face's
// corners with the 3-2's), and `edge` the removed edge of a 3-2 or 4-4: what
// the inverse flip needs.
FlipKind flipFaceKind(TetComplex& mesh, TetId t, int i, std::vector<TetId>& created,
                      std::array<VertexId, 2>& apexes, std::array<VertexId, 2>& edge) {
  const TetId n = mesh.tetNeighbors(t)[i];
  if (!mesh.isFinite(t) || !mesh.isFinite(n))
    return FlipKind::None;
  const Tet tv = mesh.tetVertices(t);
  const VertexId e = mesh.mirrorVertex(t, i);
  apexes = {tv[i], e};
  int neg = 0, zero = 0, mNeg = -1, mZero = -1;
  for (int m = 0; m < 3; ++m) {
    Tet x = tv;
    x[kFaceVertex[i][m]] = e;
    const int s = orient(mesh, x);
    if (s < 0)
      ++neg, mNeg = m;
    if (s == 0)
      ++zero, mZero = m;
  }
  auto edgeOpposite = [&](int m, VertexId& a, VertexId& b) {
    a = tv[kFaceVertex[i][(m + 1) % 3]];
    b = tv[kFaceVertex[i][(m + 2) % 3]];
  };
  VertexId a, b;
  if (neg == 0 && zero == 0)
    return flip23(mesh, t, i, &created) ? FlipKind::F23 : FlipKind::None;
  if (neg == 1 && zero == 0) {
    edgeOpposite(mNeg, a, b);
    edge = {a, b};
    return flip32(mesh, t, a, b, &created) ? FlipKind::F32 : FlipKind::None;
  }
  if (neg == 0 && zero == 1) {
    edgeOpposite(mZero, a, b);
    edge = {a, b};
    return flip44(mesh, t, a, b, tv[i], &created) ? FlipKind::F44 : FlipKind::None;
  }
  return FlipKind::None;
}

// Takes back the flip that made `created`: a 2-3 by the 3-2 of its new edge
// (d, e), a 3-2 by the 2-3 of its new face, a 4-4 by the 4-4 of (d, e) back
// to (a, b). Each inverse is possible: it makes the positive tets that were
// there. `restored` receives the tets it makes.
void undoFlip(TetComplex& mesh, FlipKind kind, const std::vector<TetId>& created,
              const std::array<VertexId, 2>& apexes, const std::array<VertexId, 2>& edge,
              std::vector<TetId>& restored) {
  [[maybe_unused]] bool ok = false;
  switch (kind) {
  case FlipKind::F23:
    ok = flip32(mesh, created[0], apexes[0], apexes[1], &restored);
    break;
  case FlipKind::F32:
    ok = flip23(mesh, created[0], mesh.neighborIndex(created[0], created[1]), &restored);
    break;
  case FlipKind::F44:
    ok = flip44(mesh, created[0], apexes[0], apexes[1], edge[0], &restored);
    break;
  case FlipKind::None:
    break;
  }
  assert(ok);
}

bool passesGuard(const TetComplex& mesh, const std::vector<TetId>& created, const FlipGuard& guard) {
  for (TetId c : created) {
    const Tet& tv = mesh.tetVertices(c);
    if (!guard({mesh.point(tv[0]), mesh.point(tv[1]), mesh.point(tv[2]), mesh.point(tv[3])}))
      return false;
  }
  return true;
}

// One name per face: the side with the smaller tet id.
FaceRef canonical(const TetComplex& mesh, TetId t, int i) {
  const TetId n = mesh.tetNeighbors(t)[i];
  if (n < t)
    return {n, static_cast<std::uint32_t>(mesh.neighborIndex(n, t))};
  return {t, static_cast<std::uint32_t>(i)};
}

void sortUnique(std::vector<FaceRef>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

} // namespace

FaceFlip flipFace(TetComplex& mesh, TetId t, int i, std::vector<TetId>& created) {
  created.clear();
  FaceFlip flip;
  flip.kind = flipFaceKind(mesh, t, i, created, flip.apexes, flip.edge);
  return flip;
}

void undoFaceFlip(TetComplex& mesh, const FaceFlip& flip, const std::vector<TetId>& created,
                  std::vector<TetId>& restored) {
  undoFlip(mesh, flip.kind, created, flip.apexes, flip.edge, restored);
}

namespace {

// How many entries below the top of the flips' queue its rows are asked for.
constexpr std::size_t kQueuePrefetch = 8;

// The queue's next faces, each tested by reading its tet's rows and its
// neighbour's vertex row, all at random: a miss each, half of the flips'
// time. Asked for a few entries ahead, in two steps (a neighbour's id must
// be in cache before its row can be asked for). Entries may be stale (a
// slot freed since): their reads are only skipped later, no harm.
void prefetchQueued(const TetComplex& mesh, const std::vector<FaceRef>& queue) {
  if (queue.size() <= kQueuePrefetch)
    return;
  const FaceRef& far = queue[queue.size() - 1 - kQueuePrefetch];
  __builtin_prefetch(&mesh.tetNeighbors(far.tet));
  __builtin_prefetch(&mesh.tetVertices(far.tet));
  const FaceRef& near = queue[queue.size() - 1 - kQueuePrefetch / 2];
  if (const TetId n = mesh.tetNeighbors(near.tet)[near.index]; n < mesh.tetSlots())
    __builtin_prefetch(&mesh.tetVertices(n));
}

} // namespace

Repair3Stats lawsonRepair3(TetComplex& mesh, const std::vector<TetId>& seeds, const std::atomic<bool>* cancel,
                           const FlipGuard& guard, const FlipObserver& observe) {
  Repair3Stats stats;
  // Scratch kept between calls: the optimiser repairs every iteration.
  thread_local std::vector<FaceRef> queue, deferred;
  thread_local std::vector<TetId> created, restored;
  queue.clear();
  deferred.clear();

  auto cancelled = [cancel] { return cancel != nullptr && cancel->load(std::memory_order_relaxed); };

  if (seeds.empty()) {
    if (!scanIllegalFaces(mesh, queue, cancel))
      return stats;
  } else {
    for (TetId t : seeds)
      if (t < mesh.tetSlots() && mesh.isLive(t))
        for (std::uint32_t i = 0; i < 4; ++i)
          queue.push_back({t, i});
  }

  const std::size_t maxFlips = 50 * mesh.liveTetCount() + 1000;
  std::size_t flips = 0, flipsAtPassStart = 0, steps = 0;
  for (;;) {
    while (!queue.empty()) {
      const FaceRef f = queue.back();
      queue.pop_back();
      prefetchQueued(mesh, queue);
      if ((++steps & 0x3ffu) == 0 && cancelled())
        return stats;
      const int i = static_cast<int>(f.index);
      // Entries may be stale (slot freed or reused): testing the face now in
      // that slot is harmless, and every face created since was queued.
      if (!mesh.isLive(f.tet) || isLocallyDelaunay(mesh, f.tet, i))
        continue;
      if (flips >= maxFlips) {
        deferred.push_back(canonical(mesh, f.tet, i));
        continue;
      }
      created.clear();
      std::array<VertexId, 2> apexes{}, edge{};
      const FlipKind kind = flipFaceKind(mesh, f.tet, i, created, apexes, edge);
      if (kind != FlipKind::None && guard && !passesGuard(mesh, created, guard)) {
        restored.clear();
        undoFlip(mesh, kind, created, apexes, edge, restored);
        // The face is among the restored tets' faces: defer them all (the
        // legal ones are passed over when retried and when counted).
        for (TetId c : restored)
          for (int j = 0; j < 4; ++j)
            if (mesh.isFinite(mesh.tetNeighbors(c)[j]))
              deferred.push_back(canonical(mesh, c, j));
        continue;
      }
      switch (kind) {
      case FlipKind::None:
        deferred.push_back(canonical(mesh, f.tet, i));
        continue;
      case FlipKind::F23:
        ++stats.flips23;
        break;
      case FlipKind::F32:
        ++stats.flips32;
        break;
      case FlipKind::F44:
        ++stats.flips44;
        break;
      }
      ++flips;
      if (observe)
        observe(FaceFlip{kind, apexes, edge}, created);
      // The faces inside the flipped region are Delaunay by construction;
      // its boundary faces have a new apex on one side.
      for (TetId c : created)
        for (std::uint32_t j = 0; j < 4; ++j)
          if (const TetId n = mesh.tetNeighbors(c)[j];
              std::find(created.begin(), created.end(), n) == created.end()) {
            __builtin_prefetch(&mesh.tetVertices(n)); // its test reads n's row
            queue.push_back({c, j});
          }
    }
    if (deferred.empty()) {
      stats.delaunay = true;
      return stats;
    }
    // Deferred faces may have become flippable through flips around them:
    // retry them while a pass still flips something.
    if (flips == flipsAtPassStart || flips >= maxFlips)
      break;
    flipsAtPassStart = flips;
    sortUnique(deferred);
    std::swap(queue, deferred);
    deferred.clear();
  }
  // Every illegal face left is among the deferred ones; name them afresh
  // (a slot may have been reused since) so each counts once.
  queue.clear();
  for (const FaceRef& f : deferred)
    if (mesh.isLive(f.tet) && !isLocallyDelaunay(mesh, f.tet, static_cast<int>(f.index)))
      queue.push_back(canonical(mesh, f.tet, static_cast<int>(f.index)));
  sortUnique(queue);
  stats.stuckFaces = queue.size();
  stats.delaunay = stats.stuckFaces == 0;
  return stats;
}

} // namespace vdt
