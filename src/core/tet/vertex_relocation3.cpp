#include "core/tet/vertex_relocation3.h"

#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/exact/predicates_sos.h"
#include "core/tet/delaunay3.h"
#include "core/tet/tet_local_topology.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace vdt {

namespace {

using Tet = std::array<VertexId, 4>;
// A face of the hole left by v's star: the tet outside it, and the face's
// vertices ordered so that v is on their positive side.
struct HoleFace {
  FaceKey key;
  std::array<VertexId, 3> oriented;
  TetId outside;
  int outsideIndex;
  bool filled;
};

struct FillerFace {
  FaceKey key;
  std::uint32_t filler; // index into the filler list
  int index;            // local face index in the filler
};

struct RemovalScratch {
  std::vector<TetId> star;
  std::vector<VertexId> link;
  std::vector<glm::dvec3> linkPoints;
  std::vector<HoleFace> hole;
  std::vector<Tet> fillers;
  std::vector<FillerFace> faces;
  std::vector<TetId> fillerId;
};

bool hasGhost(const TetComplex& mesh, const std::vector<TetId>& tets) {
  return std::any_of(tets.begin(), tets.end(), [&](TetId t) { return mesh.isGhost(t); });
}

// True when some tet around edge (a, b) of finite tet t is a ghost, i.e. the
// edge lies on the hull.
bool edgeOnHull(const TetComplex& mesh, TetId t, VertexId a, VertexId b) {
  TetId cur = t;
  VertexId back = firstLinkVertex(mesh, t, a, b);
  // The ring is finite in a valid complex; the cap only guards a corrupt one.
  for (std::size_t k = 0; k < mesh.tetSlots() + 1; ++k) {
    if (mesh.isGhost(cur))
      return true;
    const EdgeStep step = stepAroundEdge(mesh, cur, a, b, back);
    cur = step.next;
    if (cur == t)
      return false;
    back = step.front;
  }
  return true;
}

} // namespace

bool removeVertex(TetComplex& mesh, VertexId v) {
  if (v >= mesh.vertexCount() || mesh.vertexTet(v) == kNoTet)
    return false;
  thread_local RemovalScratch s;
  mesh.incidentTets(v, s.star);
  if (hasGhost(mesh, s.star))
    return false; // hull vertex

  // The hole's boundary: the faces opposite v, and the link vertices.
  s.hole.clear();
  s.link.clear();
  for (TetId t : s.star) {
    const auto& tv = mesh.tetVertices(t);
    const int k = mesh.indexOf(t, v);
    const auto& f = kFaceVertex[k];
    const std::array<VertexId, 3> o{tv[f[0]], tv[f[1]], tv[f[2]]};
    const TetId out = mesh.tetNeighbors(t)[k];
    s.hole.push_back({sortedFaceKey(o[0], o[1], o[2]), o, out, mesh.neighborIndex(out, t), false});
    for (VertexId w : o)
      if (std::find(s.link.begin(), s.link.end(), w) == s.link.end())
        s.link.push_back(w);
  }

  // Devillers' removal: the Delaunay tets of the link vertices in conflict
  // with v are exactly the tets of the Delaunay tetrahedralisation without v
  // inside the hole (same perturbation, so the same ties).
  s.linkPoints.clear();
  for (VertexId w : s.link)
    s.linkPoints.push_back(mesh.point(w));
  Delaunay3Result local;
  try {
    local = delaunay3(s.linkPoints);
  } catch (const InputError&) {
    return false; // a flat link: not the star of an interior vertex
  }
  if (local.mesh.vertexCount() != s.link.size())
    return false; // link points not distinct
  const glm::dvec3& pv = mesh.point(v);
  s.fillers.clear();
  for (TetId t = 0; t < local.mesh.tetSlots(); ++t) {
    if (!local.mesh.isFinite(t))
      continue;
    const auto& lv = local.mesh.tetVertices(t);
    const auto& lp = local.mesh.points();
    if (predicates::insphereSoS(lp[lv[0]], lp[lv[1]], lp[lv[2]], lp[lv[3]], pv) > 0)
      s.fillers.push_back({s.link[lv[0]], s.link[lv[1]], s.link[lv[2]], s.link[lv[3]]});
  }

  // Check, before touching the complex, that the fillers tile the hole: their
  // faces pair up inside, and the rest are the hole's faces once each, with
  // the filler on v's side. (Fails only when the complex was not Delaunay.)
  s.faces.clear();
  for (std::uint32_t k = 0; k < s.fillers.size(); ++k)
    for (int j = 0; j < 4; ++j) {
      const auto& f = kFaceVertex[j];
      s.faces.push_back({sortedFaceKey(s.fillers[k][f[0]], s.fillers[k][f[1]], s.fillers[k][f[2]]), k, j});
    }
  auto byKey = [](const auto& a, const auto& b) { return a.key < b.key; };
  std::sort(s.faces.begin(), s.faces.end(), byKey);
  std::sort(s.hole.begin(), s.hole.end(), byKey);
  std::size_t boundaryFaces = 0;
  for (std::size_t k = 0; k < s.faces.size();) {
    std::size_t e = k + 1;
    while (e < s.faces.size() && s.faces[e].key == s.faces[k].key)
      ++e;
    if (e - k > 2)
      return false;
    if (e - k == 1) {
      auto h = std::lower_bound(s.hole.begin(), s.hole.end(), s.faces[k], byKey);
      if (h == s.hole.end() || h->key != s.faces[k].key || h->filled)
        return false;
      const VertexId apex = s.fillers[s.faces[k].filler][s.faces[k].index];
      const auto& p = mesh.points();
      if (predicates::orient3d(p[h->oriented[0]], p[h->oriented[1]], p[h->oriented[2]], p[apex]) <= 0)
        return false;
      h->filled = true;
      ++boundaryFaces;
    }
    k = e;
  }
  if (boundaryFaces != s.hole.size())
    return false;

  // Rewrite. Every link vertex is on a hole face, so on a filler: allocating
  // the fillers keeps the link vertices' vertexTet current.
  for (TetId t : s.star)
    mesh.freeTet(t);
  s.fillerId.clear();
  for (const Tet& f : s.fillers)
    s.fillerId.push_back(mesh.allocateTet(f));
  for (std::size_t k = 0; k < s.faces.size();) {
    const FillerFace& a = s.faces[k];
    if (k + 1 < s.faces.size() && s.faces[k + 1].key == a.key) {
      const FillerFace& b = s.faces[k + 1];
      mesh.link(s.fillerId[a.filler], a.index, s.fillerId[b.filler], b.index);
      k += 2;
    } else {
      const auto h = std::lower_bound(s.hole.begin(), s.hole.end(), a, byKey);
      mesh.link(s.fillerId[a.filler], a.index, h->outside, h->outsideIndex);
      k += 1;
    }
  }
  mesh.detachVertex(v);
  return true;
}

bool relocateVertex(TetComplex& mesh, VertexId v, const glm::dvec3& to) {
  if (v >= mesh.vertexCount() || mesh.vertexTet(v) == kNoTet)
    return false;
  if (!std::isfinite(to.x) || !std::isfinite(to.y) || !std::isfinite(to.z))
    return false;
  if (to == mesh.point(v))
    return true;
  thread_local std::vector<TetId> star;
  mesh.incidentTets(v, star);
  if (hasGhost(mesh, star))
    return false; // hull vertices are fixed

  // Where `to` lies, in the complex as it is (v still in it, at its old
  // place; the hull is the same with or without v). The smallest simplex of
  // the located tet containing `to` tells a duplicate (a vertex) and a point
  // on the hull (a hull face or edge), both refused: `to` must be strictly
  // inside so that v stays an interior vertex.
  const TetId t = locatePoint(mesh, to, mesh.vertexTet(v));
  if (t == kNoTet || !mesh.isFinite(t))
    return false;
  const auto tv = mesh.tetVertices(t);
  const auto& p = mesh.points();
  std::array<VertexId, 4> support{};
  int supportSize = 0, zeroFace = -1;
  for (int i = 0; i < 4; ++i) {
    std::array<glm::dvec3, 4> q{p[tv[0]], p[tv[1]], p[tv[2]], p[tv[3]]};
    q[i] = to; // the sign of `to`'s barycentric coordinate i
    const int o = predicates::orient3d(q[0], q[1], q[2], q[3]);
    if (o < 0)
      return false; // not in t after all: refuse rather than guess
    if (o > 0)
      support[supportSize++] = tv[i];
    else
      zeroFace = i;
  }
  if (supportSize == 1)
    return false; // `to` is another vertex (v itself was handled above)
  if (supportSize == 3 && mesh.isGhost(mesh.tetNeighbors(t)[zeroFace]))
    return false;
  if (supportSize == 2 && edgeOnHull(mesh, t, support[0], support[1]))
    return false;

  // A vertex of t other than v survives the removal: its tet is the hint.
  const VertexId anchor = tv[0] != v ? tv[0] : tv[1];
  const glm::dvec3 from = mesh.point(v);
  if (!removeVertex(mesh, v))
    return false;
  mesh.setPoint(v, to);
  if (insertVertex(mesh, v, mesh.vertexTet(anchor)) != kNoTet)
    return true;
  // Unreachable after the checks above; restore anyway. The perturbed
  // Delaunay tetrahedralisation is unique, so re-inserting at the old place
  // gives back the same tets.
  mesh.setPoint(v, from);
  insertVertex(mesh, v, mesh.vertexTet(anchor));
  return false;
}

} // namespace vdt
