#include "ui/panels/snapshot_metrics2.h"

#include "core/tri/quality2.h"
#include "optim/energy/lobachevsky.h"
#include "optim/energy/triangle_energy.h"

#include <algorithm>
#include <numbers>

namespace vdt::ui {

namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;

std::uint64_t directedKey(std::uint32_t from, std::uint32_t to) {
  return (std::uint64_t(from) << 32) | to;
}
} // namespace

std::vector<double> snapshotCrossRatios(std::span<const glm::dvec2> positions,
                                        std::span<const std::array<std::uint32_t, 3>> triangles) {
  // Directed edge -> apex on its left, sorted for lookup: a flat array
  // beats a hash map at 10^5 triangles and allocates once.
  struct Apex {
    std::uint64_t key;
    std::uint32_t apex;
  };
  std::vector<Apex> apexes;
  apexes.reserve(3 * triangles.size());
  for (const auto& t : triangles)
    for (int i = 0; i < 3; ++i)
      apexes.push_back(
          {directedKey(t[std::size_t(i)], t[std::size_t((i + 1) % 3)]), t[std::size_t((i + 2) % 3)]});
  std::sort(apexes.begin(), apexes.end(), [](const Apex& p, const Apex& q) { return p.key < q.key; });

  std::vector<double> rho;
  rho.reserve(apexes.size() / 2);
  for (const auto& e : apexes) {
    const auto a = std::uint32_t(e.key >> 32), b = std::uint32_t(e.key & 0xffffffffu);
    if (a > b)
      continue; // each edge once, from its a < b direction
    const std::uint64_t back = directedKey(b, a);
    const auto it = std::lower_bound(apexes.begin(), apexes.end(), back,
                                     [](const Apex& p, std::uint64_t k) { return p.key < k; });
    if (it == apexes.end() || it->key != back)
      continue; // hull edge
    rho.push_back(crossRatio(positions[a], positions[b], positions[e.apex], positions[it->apex]));
  }
  return rho;
}

SnapshotMetrics2 computeMetrics2(const Snapshot2& s) {
  SnapshotMetrics2 m;
  m.anglesDeg.reserve(3 * s.triangles.size());
  std::size_t in50to70 = 0, minBelow30 = 0;
  m.angleMinDeg = s.triangles.empty() ? 0.0 : 180.0;
  for (const auto& t : s.triangles) {
    const auto ang = angles2(s.positions[t[0]], s.positions[t[1]], s.positions[t[2]]);
    double smallest = 180.0;
    for (double a : ang) {
      const double d = a * kDeg;
      m.anglesDeg.push_back(d);
      smallest = std::min(smallest, d);
      m.angleMaxDeg = std::max(m.angleMaxDeg, d);
      if (d >= 50.0 && d <= 70.0)
        ++in50to70;
    }
    m.angleMinDeg = std::min(m.angleMinDeg, smallest);
    if (smallest < 30.0)
      ++minBelow30;
  }
  if (!s.triangles.empty()) {
    m.fracAngles50to70 = double(in50to70) / double(m.anglesDeg.size());
    m.fracMinAngleLt30 = double(minBelow30) / double(s.triangles.size());
    m.energyRatio = s.energy / (double(s.triangles.size()) * kTriangleEnergyMax);
  }
  m.crossRatios = snapshotCrossRatios(s.positions, s.triangles);
  if (!m.crossRatios.empty()) {
    const auto near1 = std::count_if(m.crossRatios.begin(), m.crossRatios.end(),
                                     [](double r) { return r >= 0.9 && r <= 1.1; });
    m.fracCrossRatio09to11 = double(near1) / double(m.crossRatios.size());
  }
  return m;
}

TriangleInspection inspectTriangle(const Snapshot2& s, int triangle) {
  TriangleInspection r;
  if (triangle < 0 || std::size_t(triangle) >= s.triangles.size())
    return r;
  r.valid = true;
  r.vertices = s.triangles[std::size_t(triangle)];
  for (std::size_t i = 0; i < 3; ++i) {
    r.positions[i] = s.positions[r.vertices[i]];
    r.fixed[i] = r.vertices[i] < s.fixed.size() && s.fixed[r.vertices[i]] != 0;
  }
  const auto ang = triangleAngles(r.positions[0], r.positions[1], r.positions[2]);
  for (std::size_t i = 0; i < 3; ++i) {
    r.anglesDeg[i] = ang[i] * kDeg;
    r.lambda[i] = lobachevsky(ang[i]);
  }
  const TriangleEnergyGradient g = triangleEnergyGradient(r.positions[0], r.positions[1], r.positions[2]);
  r.energy = g.energy;
  r.energyRatio = g.energy / kTriangleEnergyMax;
  r.gradient = g.grad;
  return r;
}

} // namespace vdt::ui
