#include "core/tet/validate3.h"

#include "core/exact/predicates.h"
#include "core/exact/predicates_sos.h"

#include <algorithm>
#include <utility>

namespace vdt {
namespace {

using glm::dvec3;
using predicates::orient3d;

using Report = ValidationReport;

std::string vertexName(VertexId v) {
  if (v == kInfinite)
    return "inf";
  if (v == kNoVertex)
    return "none";
  return std::to_string(v);
}

std::string tetName(const TetComplex& m, TetId t) {
  const auto& v = m.tetVertices(t);
  return "tet " + std::to_string(t) + " (" + vertexName(v[0]) + ", " + vertexName(v[1]) + ", " +
         vertexName(v[2]) + ", " + vertexName(v[3]) + ")";
}

std::array<VertexId, 3> faceOf(const std::array<VertexId, 4>& v, int i) {
  return {v[kFaceVertex[i][0]], v[kFaceVertex[i][1]], v[kFaceVertex[i][2]]};
}

std::array<VertexId, 3> sorted(std::array<VertexId, 3> f) {
  std::sort(f.begin(), f.end());
  return f;
}

// Do the ordered faces x and y hold the same vertices in opposite cyclic
// orders? That is how two consistently oriented tets see their common face.
bool oppositeOrientation(const std::array<VertexId, 3>& x, const std::array<VertexId, 3>& y) {
  for (int p = 0; p < 3; ++p)
    if (x[p] == y[0])
      return y[1] == x[(p + 2) % 3] && y[2] == x[(p + 1) % 3];
  return false;
}

// Ids: anything wrong here would make the later checks read out of bounds,
// so they run only when this passes. (The arrays' sizes agree by
// construction: TetComplex keeps them private.)
void checkIds(const TetComplex& m, Report& rep) {
  const std::size_t nv = m.vertexCount(), slots = m.tetSlots();
  for (TetId t = 0; t < slots; ++t) {
    if (!m.isLive(t))
      continue;
    const auto& v = m.tetVertices(t);
    int infinite = 0;
    for (int i = 0; i < 4; ++i) {
      if (v[i] == kInfinite)
        ++infinite;
      else if (v[i] >= nv)
        rep.add(tetName(m, t) + " refers to vertex " + vertexName(v[i]) + " of " + std::to_string(nv));
      for (int j = 0; j < i; ++j)
        if (v[i] == v[j])
          rep.add(tetName(m, t) + " repeats vertex " + vertexName(v[i]));
      const TetId n = m.tetNeighbors(t)[i];
      if (n >= slots || !m.isLive(n) || n == t)
        rep.add(tetName(m, t) + " has neighbour " + (n == kNoTet ? std::string("none") : std::to_string(n)) +
                " across face " + std::to_string(i) + ", not a live tet");
    }
    if (infinite > 1)
      rep.add(tetName(m, t) + " has more than one infinite vertex");
  }
}

void checkAdjacency(const TetComplex& m, Report& rep) {
  struct FaceKey {
    std::array<VertexId, 3> key;
    TetId tet;
  };
  std::vector<FaceKey> faces;
  faces.reserve(m.liveTetCount() * 4);
  for (TetId t = 0; t < m.tetSlots(); ++t) {
    if (!m.isLive(t))
      continue;
    const auto& tv = m.tetVertices(t);
    for (int i = 0; i < 4; ++i) {
      const TetId n = m.tetNeighbors(t)[i];
      faces.push_back({sorted(faceOf(tv, i)), t});
      const int j = m.neighborIndex(n, t);
      if (j < 0) {
        rep.add(tetName(m, t) + " has neighbour " + tetName(m, n) + " across face " + std::to_string(i) +
                ", which does not have it back");
        continue;
      }
      const auto x = faceOf(tv, i), y = faceOf(m.tetVertices(n), j);
      if (sorted(x) != sorted(y))
        rep.add(tetName(m, t) + " and its neighbour " + tetName(m, n) +
                " do not share the three vertices of face " + std::to_string(i));
      else if (!oppositeOrientation(x, y))
        rep.add(tetName(m, t) + " and its neighbour " + tetName(m, n) + " are inconsistently oriented");
    }
    const int inf = m.infiniteIndex(t);
    if (inf >= 0 && m.isGhost(m.tetNeighbors(t)[inf]))
      rep.add("ghost " + tetName(m, t) + " has no finite tet across its hull face");
  }
  std::sort(faces.begin(), faces.end(), [](const FaceKey& a, const FaceKey& b) { return a.key < b.key; });
  for (std::size_t k = 0; k < faces.size();) {
    std::size_t e = k + 1;
    while (e < faces.size() && faces[e].key == faces[k].key)
      ++e;
    if (e - k != 2)
      rep.add("face (" + vertexName(faces[k].key[0]) + ", " + vertexName(faces[k].key[1]) + ", " +
              vertexName(faces[k].key[2]) + ") is in " + std::to_string(e - k) + " tets, not 2");
    k = e;
  }
}

void checkVertices(const TetComplex& m, Report& rep, std::vector<char>& used, std::vector<char>& onHull) {
  const std::size_t nv = m.points().size();
  used.assign(nv, 0);
  onHull.assign(nv, 0);
  for (TetId t = 0; t < m.tetSlots(); ++t) {
    if (!m.isLive(t))
      continue;
    const bool ghost = m.isGhost(t);
    for (VertexId w : m.tetVertices(t)) {
      if (w == kInfinite)
        continue;
      used[w] = 1;
      if (ghost)
        onHull[w] = 1;
    }
  }
  for (VertexId v = 0; v < nv; ++v) {
    const TetId t = m.vertexTet(v);
    if (t == kNoTet) {
      if (used[v])
        rep.add("vertex " + std::to_string(v) + " is in tets but has no vertexTet");
    } else if (t >= m.tetSlots() || !m.isLive(t) || m.indexOf(t, v) < 0) {
      rep.add("vertexTet of vertex " + std::to_string(v) + " is tet " + std::to_string(t) +
              ", not a live tet containing it");
    }
    if (m.isOnHull(v) != (onHull[v] != 0))
      rep.add("vertex " + std::to_string(v) +
              (onHull[v] ? " is on the hull but not flagged on-hull"
                         : " is flagged on-hull but not on the hull"));
  }
}

void checkOrientation(const TetComplex& m, Report& rep) {
  const auto& P = m.points();
  for (TetId t = 0; t < m.tetSlots(); ++t) {
    if (!m.isFinite(t))
      continue;
    const auto& v = m.tetVertices(t);
    const int o = orient3d(P[v[0]], P[v[1]], P[v[2]], P[v[3]]);
    if (o <= 0)
      rep.addNotPositive(tetName(m, t) + (o == 0 ? " is flat" : " is inverted"));
  }
}

// For each ghost and each ghost beside it (across an edge of the hull), the
// other ghost's finite vertex must not be beyond this ghost's hull face
// (convexity) and, when coplanar with it, must not be inside its
// circumcircle (the hull faces of a plane are Delaunay in that plane).
void checkHull(const TetComplex& m, const ValidateOptions& opt, Report& rep) {
  const auto& P = m.points();
  for (TetId g = 0; g < m.tetSlots(); ++g) {
    if (!m.isLive(g))
      continue;
    const int inf = m.infiniteIndex(g);
    if (inf < 0)
      continue;
    const auto f = faceOf(m.tetVertices(g), inf);
    const dvec3 &a = P[f[0]], &b = P[f[1]], &c = P[f[2]];
    const VertexId inner = m.mirrorVertex(g, inf);
    for (int j = 0; j < 4; ++j) {
      if (j == inf)
        continue;
      const TetId h = m.tetNeighbors(g)[j];
      const VertexId d = m.mirrorVertex(g, j);
      if (d == kInfinite)
        continue; // reported by checkAdjacency
      if (opt.requireConvexHull && orient3d(a, b, c, P[d]) > 0)
        rep.add("hull not convex: vertex " + std::to_string(d) + " of ghost " + tetName(m, h) +
                " is beyond the hull face of ghost " + tetName(m, g));
      else if (opt.requireDelaunay && !m.isDomain() &&
               predicates::ghostConflictSoS(a, b, c, P[inner], P[d]) > 0)
        rep.add("hull face of ghost " + tetName(m, g) + " is not Delaunay in its plane: vertex " +
                std::to_string(d) + " is inside its circumcircle");
    }
  }
}

// The finite tets must cover the space once. The face pairing checked above
// already makes the number of tets containing a point, d(x), change only
// across hull faces (crossing an interior face leaves one positive tet and
// enters the other), so d equals the winding number of the hull surface. A
// sum of volumes cannot see a surface that winds twice: the signed tet
// volumes sum to the signed volume the hull faces enclose identically, by
// that same pairing, so the floating comparison this replaces could only
// ever report rounding (a false alarm on nearly flat tets, issue 13) and
// never caught a double cover. Instead d is counted exactly at one point x,
// the first finite tet's vertex a pushed into that tet along its edges:
// x = a + e(b - a) + e^2(c - a) + e^3(d - a) for an infinitesimal e > 0.
// orient3d is affine in its last point, so the side of x of a plane is the
// side of the first of a, b, c, d that is off it; as a, b, c, d span space,
// x lies on no face plane and the count is exact, with orient3d alone.
void checkCoverage(const TetComplex& m, Report& rep) {
  const auto& P = m.points();
  TetId first = kNoTet;
  for (TetId t = 0; t < m.tetSlots() && first == kNoTet; ++t)
    if (m.isFinite(t))
      first = t;
  if (first == kNoTet) {
    rep.add("the complex has no finite tets");
    return;
  }
  const auto& x = m.tetVertices(first);
  auto side = [&](const dvec3& p, const dvec3& q, const dvec3& r) {
    for (VertexId w : x)
      if (const int o = orient3d(p, q, r, P[w]); o != 0)
        return o;
    return 0; // only when the first tet is flat, reported by checkOrientation
  };
  std::size_t cover = 0;
  for (TetId t = 0; t < m.tetSlots(); ++t) {
    if (!m.isFinite(t))
      continue;
    const auto& v = m.tetVertices(t);
    // Inside when x is on the tet's side of each face, i.e. where the
    // opposite vertex is: orient3d(face with x in place of vertex i) > 0.
    const dvec3 &a = P[v[0]], &b = P[v[1]], &c = P[v[2]], &d = P[v[3]];
    if (side(b, d, c) > 0 && side(a, c, d) > 0 && side(a, d, b) > 0 && side(a, b, c) > 0)
      ++cover;
  }
  if (cover != 1)
    rep.add("the finite tets cover a point inside " + tetName(m, first) + " " + std::to_string(cover) +
            " times, not once (the hull surface winds round it " + std::to_string(cover) + " times)");
}

// V - E + F - T of the finite complex must be that of its solid: 1 for a
// convex hull (a ball); for a domain, half the boundary surface's V - E + F
// (a compact 3-manifold's χ is half its boundary's), e.g. 0 for a solid
// torus, 2 for a ball with a cavity.
void checkEuler(const TetComplex& m, const std::vector<char>& used, const ValidateOptions& opt, Report& rep) {
  std::size_t tets = 0, ghosts = 0;
  std::vector<VertexId> boundary;
  std::vector<std::uint64_t> edges;
  edges.reserve(m.liveTetCount() * 6);
  for (TetId t = 0; t < m.tetSlots(); ++t) {
    if (!m.isLive(t))
      continue;
    if (m.isGhost(t)) {
      ++ghosts;
      for (VertexId v : m.tetVertices(t))
        if (v != kInfinite)
          boundary.push_back(v);
      continue;
    }
    ++tets;
    const auto& v = m.tetVertices(t);
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        edges.push_back((std::uint64_t{std::min(v[i], v[j])} << 32) | std::max(v[i], v[j]));
  }
  std::sort(edges.begin(), edges.end());
  const auto e = static_cast<long long>(std::unique(edges.begin(), edges.end()) - edges.begin());
  const auto vtx = static_cast<long long>(std::count(used.begin(), used.end(), char{1}));
  const auto f = static_cast<long long>((4 * tets + ghosts) / 2);
  const long long chi = vtx - e + f - static_cast<long long>(tets);
  std::sort(boundary.begin(), boundary.end());
  const auto vb = static_cast<long long>(std::unique(boundary.begin(), boundary.end()) - boundary.begin());
  // Each boundary face is a ghost; each boundary edge lies in two of them.
  const long long surfaceChi = vb - 3 * static_cast<long long>(ghosts) / 2 + static_cast<long long>(ghosts);
  const long long expected = opt.requireConvexHull ? 1 : surfaceChi / 2;
  if (chi != expected)
    rep.add("Euler characteristic V - E + F - T = " + std::to_string(vtx) + " - " + std::to_string(e) +
            " + " + std::to_string(f) + " - " + std::to_string(tets) + " = " + std::to_string(chi) +
            ", not " + std::to_string(expected) +
            (opt.requireConvexHull ? "" : " (half the boundary surface's)"));
}

void checkDelaunay(const TetComplex& m, Report& rep) {
  const auto& P = m.points();
  for (TetId t = 0; t < m.tetSlots(); ++t) {
    if (!m.isFinite(t))
      continue;
    const auto& v = m.tetVertices(t);
    for (int i = 0; i < 4; ++i) {
      const TetId n = m.tetNeighbors(t)[i];
      if (n < t || m.isGhost(n) || m.isInterface(t, i))
        continue; // each finite-finite face once; interfaces are constraints
      const VertexId d = m.mirrorVertex(t, i);
      if (predicates::insphereSoS(P[v[0]], P[v[1]], P[v[2]], P[v[3]], P[d]) > 0)
        rep.addNotDelaunay("face " + std::to_string(i) + " of " + tetName(m, t) +
                           " is not locally Delaunay: vertex " + std::to_string(d) + " of " + tetName(m, n) +
                           " is inside its circumsphere");
    }
  }
}

} // namespace

Validation validate3(const TetComplex& mesh, const ValidateOptions& options) {
  Report rep;
  checkIds(mesh, rep);
  if (rep.count() == 0)
    checkAdjacency(mesh, rep);
  if (rep.count() == 0) {
    // Combinatorics are sound: the geometric checks can follow neighbours.
    std::vector<char> used, onHull;
    checkVertices(mesh, rep, used, onHull);
    checkOrientation(mesh, rep);
    checkHull(mesh, options, rep);
    checkCoverage(mesh, rep);
    checkEuler(mesh, used, options, rep);
    if (options.requireDelaunay)
      checkDelaunay(mesh, rep);
  }
  return std::move(rep).finish();
}

} // namespace vdt
