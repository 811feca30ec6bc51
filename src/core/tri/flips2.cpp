#include "core/tri/flips2.h"

#include "core/exact/predicates.h"
#include "core/tri/constraints2.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace vdt {

using predicates::incircle;
using predicates::orient2d;

bool isIllegalEdge(const Mesh2& mesh, Mesh2::EdgeHandle e) {
  if (mesh.is_boundary(e) || isConstrained(mesh, e))
    return false;
  const EdgeQuad q = edgeQuad(mesh, e);
  return incircle(q.a, q.b, q.c, q.d) > 0;
}

bool isFlipConvex(const Mesh2& mesh, Mesh2::EdgeHandle e) {
  if (mesh.is_boundary(e))
    return false;
  const EdgeQuad q = edgeQuad(mesh, e);
  // After the flip the triangles are (c, a, d) and (d, b, c).
  return orient2d(q.c, q.a, q.d) > 0 && orient2d(q.d, q.b, q.c) > 0;
}

void flipEdge(Mesh2& mesh, Mesh2::EdgeHandle e) {
  // a0 a1 a2 cycle one triangle and b0 b1 b2 the other; a0, b0 are the halves of e.
  const auto a0 = mesh.halfedge_handle(e, 0), b0 = mesh.halfedge_handle(e, 1);
  const auto a1 = mesh.next_halfedge_handle(a0), a2 = mesh.next_halfedge_handle(a1);
  const auto b1 = mesh.next_halfedge_handle(b0), b2 = mesh.next_halfedge_handle(b1);
  const auto va0 = mesh.to_vertex_handle(a0), va1 = mesh.to_vertex_handle(a1);
  const auto vb0 = mesh.to_vertex_handle(b0), vb1 = mesh.to_vertex_handle(b1);
  const auto fa = mesh.face_handle(a0), fb = mesh.face_handle(b0);

  mesh.set_vertex_handle(a0, va1);
  mesh.set_vertex_handle(b0, vb1);
  mesh.set_next_halfedge_handle(a0, a2);
  mesh.set_next_halfedge_handle(a2, b1);
  mesh.set_next_halfedge_handle(b1, a0);
  mesh.set_next_halfedge_handle(b0, b2);
  mesh.set_next_halfedge_handle(b2, a1);
  mesh.set_next_halfedge_handle(a1, b0);
  mesh.set_face_handle(a1, fb);
  mesh.set_face_handle(b1, fa);
  mesh.set_halfedge_handle(fa, a0);
  mesh.set_halfedge_handle(fb, b0);
  // The old endpoints may have pointed at a half of e; both halves were
  // interior, so any other outgoing interior halfedge keeps boundary flags right.
  if (mesh.halfedge_handle(va0) == b0)
    mesh.set_halfedge_handle(va0, a1);
  if (mesh.halfedge_handle(vb0) == a0)
    mesh.set_halfedge_handle(vb0, b1);
}

Repair2Stats lawsonRepair2(Mesh2& mesh, std::span<const Mesh2::EdgeHandle> seeds) {
  Repair2Stats result;
  // No "already queued" marks: they would cost O(edges) per call, and the
  // thesis scheme calls this once per vertex. A duplicate costs one test.
  std::vector<Mesh2::EdgeHandle> stack(seeds.begin(), seeds.end());
  while (!stack.empty()) {
    const auto e = stack.back();
    stack.pop_back();
    // An illegal edge of a valid triangulation always bounds a strictly
    // convex quadrilateral; the convexity test guards the invariant anyway.
    if (!isIllegalEdge(mesh, e) || !isFlipConvex(mesh, e))
      continue;
    flipEdge(mesh, e);
    ++result.flips;
    result.flippedEdges.push_back(e.idx());
    const auto h = mesh.halfedge_handle(e, 0);
    const auto o = mesh.opposite_halfedge_handle(h);
    for (auto k : {mesh.next_halfedge_handle(h), mesh.prev_halfedge_handle(h), mesh.next_halfedge_handle(o),
                   mesh.prev_halfedge_handle(o)})
      stack.push_back(mesh.edge_handle(k));
  }
  return result;
}

std::vector<Mesh2::EdgeHandle> illegalEdges(const Mesh2& mesh, const std::atomic<bool>* cancel) {
  std::vector<char> illegal(mesh.n_edges(), 0);
  tbb::parallel_for(tbb::blocked_range<int>(0, static_cast<int>(mesh.n_edges()), 4096), [&](const auto& r) {
    if (cancel && cancel->load(std::memory_order_relaxed))
      return;
    for (int e = r.begin(); e != r.end(); ++e)
      illegal[static_cast<std::size_t>(e)] = isIllegalEdge(mesh, Mesh2::EdgeHandle(e));
  });
  std::vector<Mesh2::EdgeHandle> result;
  for (std::size_t e = 0; e < illegal.size(); ++e)
    if (illegal[e])
      result.emplace_back(static_cast<int>(e));
  return result;
}

Repair2Stats lawsonRepairAll2(Mesh2& mesh) {
  const std::vector<Mesh2::EdgeHandle> seeds = illegalEdges(mesh);
  return lawsonRepair2(mesh, seeds);
}

} // namespace vdt
