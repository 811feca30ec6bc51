// The last stage: Lawson's flips over the carved triangulation, constrained
// edges never flipped, to the constrained Delaunay triangulation. Under the
// perturbed incircle test every flip lowers the perturbed lifted surface, so
// the flips end, and they end at the one triangulation in which no
// unconstrained edge is perturbed-illegal: the CDT of the perturbed points,
// which is a CDT of the actual ones (perturbed-legal implies incircle <= 0).
#include "core/exact/predicates_sos2.h"
#include "core/tri/cdt2_detail.h"
#include "core/tri/constraints2.h"
#include "core/tri/flips2.h"

namespace vdt::cdt2 {
namespace {

bool isIllegalSoS(const Mesh2& mesh, Mesh2::EdgeHandle e) {
  if (mesh.is_boundary(e) || isConstrained(mesh, e))
    return false;
  const EdgeQuad q = edgeQuad(mesh, e);
  return predicates::incircleSoS(q.a, q.b, q.c, q.d) > 0;
}

} // namespace

std::size_t flipToCdt(Mesh2& mesh) {
  std::vector<Mesh2::EdgeHandle> stack;
  for (auto e : mesh.edges())
    stack.push_back(e);
  std::size_t flips = 0;
  while (!stack.empty()) {
    const auto e = stack.back();
    stack.pop_back();
    // A perturbed-illegal edge bounds a strictly convex quadrilateral (its
    // four points are cocircular or the apex is strictly inside); the test
    // guards that anyway.
    if (!isIllegalSoS(mesh, e) || !isFlipConvex(mesh, e))
      continue;
    flipEdge(mesh, e);
    ++flips;
    const auto h = mesh.halfedge_handle(e, 0);
    const auto o = mesh.opposite_halfedge_handle(h);
    for (auto k : {mesh.next_halfedge_handle(h), mesh.prev_halfedge_handle(h), mesh.next_halfedge_handle(o),
                   mesh.prev_halfedge_handle(o)})
      stack.push_back(mesh.edge_handle(k));
  }
  return flips;
}

} // namespace vdt::cdt2
