#include "optim/energy/triangle_soup.h"

namespace vdt {

TriangleSoup TriangleSoup::fromMesh(const Mesh2& mesh) {
  TriangleSoup s;
  s.pos.resize(mesh.n_vertices());
  s.fixed.resize(mesh.n_vertices());
  for (auto v : mesh.vertices()) {
    s.pos[static_cast<std::size_t>(v.idx())] = pos2(mesh, v);
    s.fixed[static_cast<std::size_t>(v.idx())] = mesh.is_boundary(v) ? 1 : 0;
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
  const std::size_t nv = pos.size();
  incStart.assign(nv + 1, 0);
  for (const auto& t : tris)
    for (auto v : t)
      ++incStart[v + 1];
  for (std::size_t v = 0; v < nv; ++v)
    incStart[v + 1] += incStart[v];
  incCorner.resize(3 * tris.size());
  std::vector<std::uint32_t> fill(incStart.begin(), incStart.end() - 1);
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (std::uint32_t k = 0; k < 3; ++k)
      incCorner[fill[tris[t][k]]++] = static_cast<std::uint32_t>(3 * t + k);
}

} // namespace vdt
