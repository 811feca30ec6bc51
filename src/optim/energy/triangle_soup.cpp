#include "optim/energy/triangle_soup.h"

#include "core/tri/constraints2.h"
#include "optim/energy/corner_incidence.h"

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

void TriangleSoup::updateConnectivity(const Mesh2& mesh) {
  tris.resize(mesh.n_faces());
  for (auto f : mesh.faces()) {
    auto h = mesh.halfedge_handle(f);
    auto& t = tris[static_cast<std::size_t>(f.idx())];
    for (int k = 0; k < 3; ++k, h = mesh.next_halfedge_handle(h))
      t[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(mesh.from_vertex_handle(h).idx());
  }
  buildCornerIncidence<3>(pos.size(), tris, incStart, incCorner);
}

} // namespace vdt
