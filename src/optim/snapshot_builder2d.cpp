#include "snapshot_builder2d.h"

#include "core/quality2d.h"
#include "triangle_energy.h"

#include <algorithm>
#include <numbers>

namespace vdt {

Snapshot2 makeSnapshot2(const Mesh2& mesh, int iteration, double energy,
                        const std::vector<int>& flippedEdges) {
  Snapshot2 s;
  s.iteration = iteration;
  s.energy = energy;
  s.positions.resize(mesh.n_vertices());
  s.fixed.resize(mesh.n_vertices());
  for (auto v : mesh.vertices()) {
    s.positions[static_cast<std::size_t>(v.idx())] = pos2(mesh, v);
    s.fixed[static_cast<std::size_t>(v.idx())] = mesh.is_boundary(v) ? 1 : 0;
  }
  s.triangles.reserve(mesh.n_faces());
  s.minAngleDeg.reserve(mesh.n_faces());
  s.energyRatio.reserve(mesh.n_faces());
  s.radiusRatio.reserve(mesh.n_faces());
  for (auto f : mesh.faces()) {
    std::array<std::uint32_t, 3> t{};
    int k = 0;
    for (auto v : mesh.fv_range(f))
      t[static_cast<std::size_t>(k++)] = static_cast<std::uint32_t>(v.idx());
    s.triangles.push_back(t);
    const glm::dvec2 &a = s.positions[t[0]], &b = s.positions[t[1]], &c = s.positions[t[2]];
    const auto ang = angles2(a, b, c);
    s.minAngleDeg.push_back(
        static_cast<float>(std::min({ang[0], ang[1], ang[2]}) * 180.0 / std::numbers::pi));
    s.energyRatio.push_back(static_cast<float>(triangleEnergy(a, b, c) / kTriangleEnergyMax));
    s.radiusRatio.push_back(static_cast<float>(radiusRatio2(a, b, c)));
  }
  for (int e : flippedEdges) {
    if (e < 0 || static_cast<std::size_t>(e) >= mesh.n_edges())
      continue;
    const auto h = mesh.halfedge_handle(Mesh2::EdgeHandle(e), 0);
    s.flippedEdges.push_back({static_cast<std::uint32_t>(mesh.from_vertex_handle(h).idx()),
                              static_cast<std::uint32_t>(mesh.to_vertex_handle(h).idx())});
  }
  return s;
}

} // namespace vdt
