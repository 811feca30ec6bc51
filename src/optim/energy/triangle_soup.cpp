#include "optim/energy/triangle_soup.h"

#include "core/exact/predicates.h"
#include "core/tri/constraints2.h"
#include "optim/energy/corner_incidence.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>

namespace vdt {

TriangleSoup TriangleSoup::fromMesh(const Mesh2& mesh) {
  TriangleSoup s;
  s.pos.resize(mesh.n_vertices());
  s.fixed.resize(mesh.n_vertices());
  for (auto v : mesh.vertices()) {
    s.pos[static_cast<std::size_t>(v.idx())] = pos2(mesh, v);
    s.fixed[static_cast<std::size_t>(v.idx())] = isFixedVertex(mesh, v) ? 1 : 0;
  }
  s.updateConnectivity(mesh);
  return s;
}

void TriangleSoup::readTriangle(const Mesh2& mesh, std::size_t t) {
  const Mesh2::FaceHandle f(static_cast<int>(t));
  auto h = mesh.halfedge_handle(f);
  std::uint8_t scan = 0;
  for (std::size_t k = 0; k < 3; ++k, h = mesh.next_halfedge_handle(h)) {
    tris[t][k] = static_cast<std::uint32_t>(mesh.from_vertex_handle(h).idx());
    const auto o = mesh.opposite_halfedge_handle(h);
    const auto other = mesh.face_handle(o);
    apexAcross[t][k] =
        other.is_valid()
            ? static_cast<std::uint32_t>(mesh.to_vertex_handle(mesh.next_halfedge_handle(o)).idx())
            : kNoVertex;
    if (other.is_valid() && static_cast<std::size_t>(other.idx()) > t &&
        !isConstrained(mesh, mesh.edge_handle(h)))
      scan = static_cast<std::uint8_t>(scan | (1u << k));
  }
  scanSides[t] = scan;
}

void TriangleSoup::updateConnectivity(const Mesh2& mesh) {
  tris.resize(mesh.n_faces());
  apexAcross.resize(mesh.n_faces());
  scanSides.resize(mesh.n_faces());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tris.size(), 4096), [&](const auto& r) {
    for (std::size_t t = r.begin(); t != r.end(); ++t)
      readTriangle(mesh, t);
  });
  finishConnectivity();
}

void TriangleSoup::updateAfterFlips(const Mesh2& mesh, std::span<const int> flipped) {
  // Each flip costs a few microseconds here (the mesh's half-edges read at
  // random); past about one flip per 200 triangles the whole parallel
  // rebuild is cheaper (10^5 vertices: 5 ms, the cost of ~1000 flips).
  if (200 * flipped.size() > tris.size()) {
    updateConnectivity(mesh);
    return;
  }
  // A flip rewrites its two faces and the links of the four around them
  // (their sides' opposite half-edges now belong to the other face).
  std::vector<std::uint32_t> changed;
  changed.reserve(8 * flipped.size());
  for (int e : flipped)
    for (int side = 0; side < 2; ++side) {
      const auto f = mesh.face_handle(mesh.halfedge_handle(Mesh2::EdgeHandle(e), side));
      changed.push_back(static_cast<std::uint32_t>(f.idx()));
      for (auto g : mesh.ff_range(f))
        changed.push_back(static_cast<std::uint32_t>(g.idx()));
    }
  std::sort(changed.begin(), changed.end());
  changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
  // The corners of the changed triangles, before and after.
  std::vector<std::uint32_t> affected;
  affected.reserve(6 * changed.size());
  for (std::uint32_t t : changed)
    affected.insert(affected.end(), tris[t].begin(), tris[t].end());
  for (std::uint32_t t : changed)
    readTriangle(mesh, t);
  for (std::uint32_t t : changed)
    affected.insert(affected.end(), tris[t].begin(), tris[t].end());
  std::sort(affected.begin(), affected.end());
  affected.erase(std::unique(affected.begin(), affected.end()), affected.end());
  patchIncidence(changed, affected);
  connectivityStamp = freshConnectivityStamp();
}

void TriangleSoup::patchIncidence(std::span<const std::uint32_t> changed,
                                  std::span<const std::uint32_t> affected) {
  // Only the rows of the affected vertices change: each keeps its corners
  // in unchanged triangles and gains those in changed ones, in increasing
  // order as buildCornerIncidence makes them. The other rows move as whole
  // runs (the triangle count, so the corner count, is the same).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> gained; // (vertex, corner)
  gained.reserve(3 * changed.size());
  for (std::uint32_t t : changed)
    for (std::uint32_t k = 0; k < 3; ++k)
      gained.push_back({tris[t][k], 3 * t + k});
  std::sort(gained.begin(), gained.end());
  std::vector<char> changedFlag(tris.size(), 0);
  for (std::uint32_t t : changed)
    changedFlag[t] = 1;
  auto isChanged = [&](std::uint32_t corner) { return changedFlag[corner / 3] != 0; };
  std::vector<std::uint32_t> start(incStart.size()), corner(incCorner.size());
  std::size_t next = 0; // into affected
  std::size_t g = 0;    // into gained
  std::uint32_t out = 0;
  const std::size_t n = pos.size();
  for (std::size_t v = 0; v < n;) {
    if (next < affected.size() && affected[next] == v) {
      start[v] = out;
      // The kept corners and the gained ones, merged in increasing order.
      std::uint32_t i = incStart[v];
      const std::uint32_t end = incStart[v + 1];
      for (;;) {
        while (i < end && isChanged(incCorner[i]))
          ++i;
        const bool haveKept = i < end, haveGained = g < gained.size() && gained[g].first == v;
        if (!haveKept && !haveGained)
          break;
        if (haveKept && (!haveGained || incCorner[i] < gained[g].second))
          corner[out++] = incCorner[i++];
        else
          corner[out++] = gained[g++].second;
      }
      ++next, ++v;
      continue;
    }
    // A run of unaffected vertices up to the next affected one: copied whole.
    const std::size_t runEnd = next < affected.size() ? affected[next] : n;
    const std::uint32_t from = incStart[v], to = incStart[runEnd];
    const std::uint32_t shift = out - from; // modulo 2^32: rows may move either way
    for (std::size_t w = v; w < runEnd; ++w)
      start[w] = incStart[w] + shift;
    std::copy(incCorner.begin() + from, incCorner.begin() + to, corner.begin() + out);
    out += to - from;
    v = runEnd;
  }
  start[n] = out;
  incStart.swap(start);
  incCorner.swap(corner);
}

void TriangleSoup::finishConnectivity() {
  buildCornerIncidence<3>(pos.size(), tris, incStart, incCorner);
  connectivityStamp = freshConnectivityStamp();
}

std::vector<Mesh2::EdgeHandle> illegalEdges(const TriangleSoup& soup, const Mesh2& mesh,
                                            const std::atomic<bool>* cancel) {
  // Each interior side is tested once, from the smaller of its triangles.
  // Bit k of illegal[t]: side k of triangle t.
  std::vector<std::uint8_t> illegal(soup.tris.size(), 0);
  std::atomic<bool> stopped{false};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, soup.tris.size(), 4096), [&](const auto& r) {
    if (cancel && cancel->load(std::memory_order_relaxed)) {
      stopped.store(true, std::memory_order_relaxed);
      return;
    }
    for (std::size_t t = r.begin(); t != r.end(); ++t) {
      const auto& tri = soup.tris[t];
      std::uint8_t bits = 0;
      for (std::size_t k = 0; k < 3; ++k) {
        if (((soup.scanSides[t] >> k) & 1u) == 0)
          continue;
        // The same determinant as isIllegalEdge's from either side of the
        // edge (the two orders differ by an even permutation), and exact.
        const glm::dvec2 &a = soup.pos[tri[k]], &b = soup.pos[tri[(k + 1) % 3]],
                         &c = soup.pos[tri[(k + 2) % 3]];
        if (predicates::incircle(a, b, c, soup.pos[soup.apexAcross[t][k]]) > 0)
          bits = static_cast<std::uint8_t>(bits | (1u << k));
      }
      illegal[t] = bits;
    }
  });
  std::vector<Mesh2::EdgeHandle> result;
  if (stopped.load())
    return result;
  for (std::size_t t = 0; t < illegal.size(); ++t) {
    if (illegal[t] == 0)
      continue;
    auto h = mesh.halfedge_handle(Mesh2::FaceHandle(static_cast<int>(t)));
    for (std::size_t k = 0; k < 3; ++k, h = mesh.next_halfedge_handle(h))
      if ((illegal[t] >> k) & 1u)
        result.push_back(mesh.edge_handle(h));
  }
  // In edge order, as the mesh's own scan lists them: the repair then makes
  // the same flips in the same order.
  std::sort(result.begin(), result.end());
  return result;
}

} // namespace vdt
