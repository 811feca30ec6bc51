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
  for (std::uint32_t t : changed)
    readTriangle(mesh, t);
  finishConnectivity();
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
