// Removing the triangles outside the domain, as Triangle's -p does: the
// triangulation covers the convex hull, the domain is what the segments
// enclose less the holes. "Outside" spreads from the triangles on unsegmented
// hull edges and from the triangles holding a hole point, stopping at
// segments.
#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/io/text_write.h"
#include "core/tri/cdt2_detail.h"
#include "core/tri/constraints2.h"

#include <string>

namespace vdt::cdt2 {
namespace {

using FH = Mesh2::FaceHandle;
using predicates::orient2d;

// The coordinates as they read back (text_write.h), piece by piece: GCC 12
// also warns falsely (-Wrestrict) on "(" + std::string.
std::string format(const glm::dvec2& p) {
  std::string s = "(";
  text::appendNumber(s, p.x);
  s += ", ";
  text::appendNumber(s, p.y);
  s += ")";
  return s;
}

// Infects every triangle whose closed area holds hole point q, and returns
// how many did. A point on a segment is ambiguous (which side is the hole?)
// and an error; on an unconstrained edge or vertex, all triangles around it
// are on the same side anyway.
std::size_t infectAtHole(const Mesh2& mesh, const Pslg& pslg, std::size_t k, std::vector<char>& infected,
                         std::vector<FH>& stack) {
  const glm::dvec2 q = pslg.holes[k];
  std::size_t found = 0;
  for (auto f : mesh.faces()) {
    auto h = mesh.halfedge_handle(f);
    bool inside = true, onSegment = false;
    for (int i = 0; i < 3 && inside; ++i, h = mesh.next_halfedge_handle(h)) {
      const int o = orient2d(pos2(mesh, mesh.from_vertex_handle(h)), pos2(mesh, mesh.to_vertex_handle(h)), q);
      inside = o >= 0;
      onSegment = onSegment || (o == 0 && isConstrained(mesh, mesh.edge_handle(h)));
    }
    if (!inside)
      continue;
    if (onSegment) {
      const std::string message = "hole " + std::to_string(k + pslg.holeBase) + " at " + format(q) +
                                  " lies on a segment; a hole point must be strictly inside the hole";
      if (!pslg.source.empty() && k < pslg.holeLine.size())
        throw InputError(pslg.source, pslg.holeLine[k], message);
      throw InputError((pslg.source.empty() ? "" : pslg.source + ": ") + message);
    }
    ++found;
    if (!infected[static_cast<std::size_t>(f.idx())]) {
      infected[static_cast<std::size_t>(f.idx())] = 1;
      stack.push_back(f);
    }
  }
  return found;
}

} // namespace

Carving carveDomain(Mesh2& mesh, const Pslg& pslg, std::vector<std::uint32_t>& vertexOf) {
  Carving carved;
  std::vector<char> infected(mesh.n_faces(), 0);
  std::vector<FH> stack;
  const auto infect = [&](FH f) {
    if (f.is_valid() && !infected[static_cast<std::size_t>(f.idx())]) {
      infected[static_cast<std::size_t>(f.idx())] = 1;
      stack.push_back(f);
    }
  };
  for (auto h : mesh.halfedges())
    if (mesh.is_boundary(h) && !isConstrained(mesh, mesh.edge_handle(h)))
      infect(mesh.opposite_face_handle(h));
  for (std::size_t k = 0; k < pslg.holes.size(); ++k)
    if (infectAtHole(mesh, pslg, k, infected, stack) == 0)
      ++carved.holesOutsideHull;
  while (!stack.empty()) {
    const FH f = stack.back();
    stack.pop_back();
    for (auto h : mesh.fh_range(f))
      if (!isConstrained(mesh, mesh.edge_handle(h)))
        infect(mesh.opposite_face_handle(h));
  }

  // Garbage collection moves vertices; a property rides along with each so
  // that the input's map can follow.
  OpenMesh::VPropHandleT<int> before;
  mesh.add_property(before);
  for (auto v : mesh.vertices())
    mesh.property(before, v) = v.idx();
  const std::size_t vertices = mesh.n_vertices();
  for (auto f : mesh.faces())
    if (infected[static_cast<std::size_t>(f.idx())]) {
      mesh.delete_face(f, true);
      ++carved.triangles;
    }
  mesh.garbage_collection();
  carved.vertices = vertices - mesh.n_vertices();
  std::vector<std::uint32_t> after(vertices, Cdt2Result::kNoVertex);
  for (auto v : mesh.vertices())
    after[static_cast<std::size_t>(mesh.property(before, v))] = static_cast<std::uint32_t>(v.idx());
  mesh.remove_property(before);
  for (auto& v : vertexOf)
    v = after[v];
  return carved;
}

} // namespace vdt::cdt2
