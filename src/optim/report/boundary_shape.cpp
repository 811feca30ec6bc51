#include "optim/report/boundary_shape.h"

#include "core/tri/constraints2.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace vdt {
namespace {

// A facet's entry: its points in lexicographic order, flattened.
template <class Point, std::size_t K> std::vector<double> entry(std::array<Point, K> p, int dim) {
  std::sort(p.begin(), p.end(), [dim](const Point& a, const Point& b) {
    for (int k = 0; k < dim; ++k)
      if (a[k] != b[k])
        return a[k] < b[k];
    return false;
  });
  std::vector<double> out;
  for (const auto& q : p)
    for (int k = 0; k < dim; ++k)
      out.push_back(q[k]);
  return out;
}

// Neumaier's compensated sum: a domain's area must compare to 1e-12 after a
// run that moved every interior vertex, over 10^5 simplices.
class CompensatedSum {
public:
  void add(double x) {
    const double t = sum_ + x;
    comp_ += std::abs(sum_) >= std::abs(x) ? (sum_ - t) + x : (x - t) + sum_;
    sum_ = t;
  }
  double value() const { return sum_ + comp_; }

private:
  double sum_ = 0.0, comp_ = 0.0;
};

} // namespace

BoundaryShape boundaryShape(const Mesh2& mesh) {
  BoundaryShape s;
  for (auto e : mesh.edges())
    if (mesh.is_boundary(e) || isConstrained(mesh, e)) {
      const auto h = mesh.halfedge_handle(e, 0);
      s.facets.push_back(entry<glm::dvec2, 2>(
          {pos2(mesh, mesh.from_vertex_handle(h)), pos2(mesh, mesh.to_vertex_handle(h))}, 2));
    }
  std::sort(s.facets.begin(), s.facets.end());
  CompensatedSum area;
  for (auto f : mesh.faces()) {
    std::array<glm::dvec2, 3> p;
    int k = 0;
    for (auto v : mesh.fv_range(f))
      p[static_cast<std::size_t>(k++)] = pos2(mesh, v);
    area.add(0.5 * ((p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[1].y - p[0].y) * (p[2].x - p[0].x)));
  }
  s.measure = area.value();
  return s;
}

BoundaryShape boundaryShape(const TetMesh& mesh) {
  BoundaryShape s;
  const bool regions = !mesh.region.empty() && mesh.region.size() == mesh.tets.size();
  struct Use {
    int count = 0;
    std::int32_t region = 0;
    bool interface = false;
  };
  std::map<std::array<std::uint32_t, 3>, Use> uses;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (int skip = 0; skip < 4; ++skip) {
      std::array<std::uint32_t, 3> f{};
      for (int i = 0, k = 0; i < 4; ++i)
        if (i != skip)
          f[static_cast<std::size_t>(k++)] = mesh.tets[t][static_cast<std::size_t>(i)];
      std::sort(f.begin(), f.end());
      Use& u = uses[f];
      const std::int32_t r = regions ? mesh.region[t] : 0;
      u.interface = u.interface || (u.count > 0 && u.region != r);
      u.region = r;
      ++u.count;
    }
  for (const auto& [f, u] : uses)
    if (u.count == 1 || u.interface)
      s.facets.push_back(entry<glm::dvec3, 3>({mesh.points[f[0]], mesh.points[f[1]], mesh.points[f[2]]}, 3));
  std::sort(s.facets.begin(), s.facets.end());
  CompensatedSum volume;
  std::map<std::int32_t, CompensatedSum> byRegion;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const auto& v = mesh.tets[t];
    // vdt's orientation: det[a-d, b-d, c-d] > 0.
    const glm::dvec3 a = mesh.points[v[0]] - mesh.points[v[3]], b = mesh.points[v[1]] - mesh.points[v[3]],
                     c = mesh.points[v[2]] - mesh.points[v[3]];
    const double vol =
        (a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) + a.z * (b.x * c.y - b.y * c.x)) / 6.0;
    volume.add(vol);
    if (regions)
      byRegion[mesh.region[t]].add(vol);
  }
  s.measure = volume.value();
  for (const auto& [tag, sum] : byRegion)
    s.regions.emplace_back(tag, sum.value());
  return s;
}

double measureChange(const BoundaryShape& before, const BoundaryShape& after) {
  if (before.measure == 0.0 && after.measure == 0.0)
    return 0.0;
  return std::abs(after.measure - before.measure) / std::abs(before.measure);
}

} // namespace vdt
