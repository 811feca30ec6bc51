#include "optim/worker/snapshot2.h"

#include "core/tri/constraints2.h"
#include "core/tri/quality2.h"
#include "optim/energy/triangle_energy.h"

#include <algorithm>
#include <array>
#include <limits>
#include <numbers>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace vdt {

namespace {

// What edge e's triangles have over the other diagonal's (mesh_state2.h).
float energyGainOfFlip(const Mesh2& mesh, Mesh2::EdgeHandle e) {
  if (mesh.is_boundary(e))
    return std::numeric_limits<float>::quiet_NaN();
  const EdgeQuad q = edgeQuad(mesh, e); // a→b the edge, c left of it, d right
  // The other diagonal c–d splits the quadrilateral a, d, b, c (counter-
  // clockwise) into a, d, c and d, b, c, both positive when it is convex.
  auto positive = [](const glm::dvec2& x, const glm::dvec2& y, const glm::dvec2& z) {
    return (y.x - x.x) * (z.y - x.y) - (y.y - x.y) * (z.x - x.x) > 0.0;
  };
  if (!positive(q.a, q.d, q.c) || !positive(q.d, q.b, q.c))
    return std::numeric_limits<float>::quiet_NaN();
  const double now = triangleEnergy(q.a, q.b, q.c) + triangleEnergy(q.b, q.a, q.d);
  const double other = triangleEnergy(q.a, q.d, q.c) + triangleEnergy(q.d, q.b, q.c);
  return static_cast<float>(now - other);
}

} // namespace

Snapshot2 Snapshot2::of(const Mesh2& mesh, int iteration, double energy, const IterationRecord2& shown,
                        const std::atomic<bool>*) {
  Snapshot2 s;
  s.iteration = iteration;
  s.energy = energy;
  s.positions.resize(mesh.n_vertices());
  s.fixed.resize(mesh.n_vertices());
  for (auto v : mesh.vertices()) {
    s.positions[static_cast<std::size_t>(v.idx())] = pos2(mesh, v);
    s.fixed[static_cast<std::size_t>(v.idx())] = isFixedVertex(mesh, v) ? 1 : 0;
  }
  s.triangles.resize(mesh.n_faces());
  for (auto f : mesh.faces()) {
    auto& t = s.triangles[static_cast<std::size_t>(f.idx())];
    int k = 0;
    for (auto v : mesh.fv_range(f))
      t[static_cast<std::size_t>(k++)] = static_cast<std::uint32_t>(v.idx());
  }
  // The per-triangle quantities cost more than the copy (atan2, Λ): in
  // parallel, since a snapshot is built after every published iteration.
  s.minAngleDeg.resize(s.triangles.size());
  s.energyRatio.resize(s.triangles.size());
  s.radiusRatio.resize(s.triangles.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, s.triangles.size(), 4096), [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const auto& t = s.triangles[i];
      const glm::dvec2 &a = s.positions[t[0]], &b = s.positions[t[1]], &c = s.positions[t[2]];
      const auto ang = angles2(a, b, c);
      s.minAngleDeg[i] = static_cast<float>(std::min({ang[0], ang[1], ang[2]}) * 180.0 / std::numbers::pi);
      s.energyRatio[i] = static_cast<float>(triangleEnergy(a, b, c) / kTriangleEnergyMax);
      s.radiusRatio[i] = static_cast<float>(radiusRatio2(a, b, c));
    }
  });
  for (int e : shown.flippedEdges) {
    if (e < 0 || static_cast<std::size_t>(e) >= mesh.n_edges())
      continue;
    const auto h = mesh.halfedge_handle(Mesh2::EdgeHandle(e), 0);
    s.flippedEdges.push_back({static_cast<std::uint32_t>(mesh.from_vertex_handle(h).idx()),
                              static_cast<std::uint32_t>(mesh.to_vertex_handle(h).idx())});
    s.flipGain.push_back(energyGainOfFlip(mesh, Mesh2::EdgeHandle(e)));
  }
  return s;
}

HistoryRow Snapshot2::historyRow(const IterationRecord2& record, const Mesh2& mesh, const Snapshot2*) {
  HistoryRow row = vdt::historyRow(record);
  double least = 180.0;
  std::size_t below10 = 0;
  for (auto f : mesh.faces()) {
    std::array<glm::dvec2, 3> p;
    std::size_t i = 0;
    for (auto v : mesh.fv_range(f))
      if (i < 3)
        p[i++] = pos2(mesh, v);
    const auto a = angles2(p[0], p[1], p[2]);
    const double smallest = std::min({a[0], a[1], a[2]}) * (180.0 / std::numbers::pi);
    least = std::min(least, smallest);
    below10 += smallest < 10.0 ? 1 : 0;
  }
  const std::size_t n = mesh.n_faces();
  row.minAngleDeg = n > 0 ? least : 0.0;
  row.fracMinAngleLt10 = n > 0 ? double(below10) / double(n) : 0.0;
  return row;
}

} // namespace vdt
