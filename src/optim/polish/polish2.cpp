#include "optim/polish/polish2.h"

#include "core/exact/predicates.h"
#include "core/tri/constraints2.h"
#include "core/tri/flips2.h"
#include "core/tri/quality2.h"
#include "optim/polish/vertex_hill_climb.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <glm/geometric.hpp>
#include <vector>

namespace vdt {
namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

using Tri = std::array<int, 3>; // vertex indices, sorted

double minAngleDeg(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  const auto t = angles2(a, b, c);
  return std::min({t[0], t[1], t[2]}) * kDegrees;
}

std::array<Mesh2::VertexHandle, 3> corners(const Mesh2& mesh, Mesh2::FaceHandle f) {
  std::array<Mesh2::VertexHandle, 3> v;
  int k = 0;
  for (auto w : mesh.fv_range(f))
    v[std::size_t(k++)] = w;
  return v;
}

Tri key(const Mesh2& mesh, Mesh2::FaceHandle f) {
  const auto v = corners(mesh, f);
  Tri t{v[0].idx(), v[1].idx(), v[2].idx()};
  std::sort(t.begin(), t.end());
  return t;
}

Mesh2::FaceHandle findFace(const Mesh2& mesh, const Tri& t) {
  for (auto f : mesh.vf_range(Mesh2::VertexHandle(t[0])))
    if (key(mesh, f) == t)
      return f;
  return Mesh2::FaceHandle();
}

class Polisher2 {
public:
  Polisher2(Mesh2& mesh, double targetDeg) : mesh_(mesh), targetDeg_(targetDeg) {}

  // Moves free vertex v when its star gets better; then flips around it.
  bool moveBetter(Mesh2::VertexHandle v, std::size_t& flips) {
    if (isFixedVertex(mesh_, v))
      return false;
    const glm::dvec2 p0 = pos2(mesh_, v);
    glm::dvec2 centroid(0.0);
    double length = 0.0;
    int count = 0;
    for (auto w : mesh_.vv_range(v)) {
      centroid += pos2(mesh_, w);
      length += glm::length(pos2(mesh_, w) - p0);
      ++count;
    }
    if (count == 0)
      return false;
    centroid /= double(count);
    length /= double(count);
    const auto better =
        betterPosition(p0, centroid, length, [&](const glm::dvec2& p) { return starGrade(v, p); });
    if (!better)
      return false;
    mesh_.set_point(v, Mesh2::Point(better->x, better->y, 0.0));
    // The star's outer edges may have become illegal: Lawson from them
    // (each flip raises the smaller angle of its pair; it never lowers the
    // mesh's smallest angle).
    seeds_.clear();
    for (auto f : mesh_.vf_range(v))
      for (auto e : mesh_.fe_range(f))
        seeds_.push_back(e);
    flips += lawsonRepair2(mesh_, seeds_).flips;
    return true;
  }

private:
  StarGrade starGrade(Mesh2::VertexHandle v, const glm::dvec2& p) {
    StarGrade s;
    for (auto f : mesh_.vf_range(v)) {
      std::array<glm::dvec2, 3> q;
      int k = 0;
      for (auto w : mesh_.fv_range(f))
        q[std::size_t(k++)] = w == v ? p : pos2(mesh_, w);
      if (predicates::orient2d(q[0], q[1], q[2]) <= 0) {
        s.valid = false;
        return s;
      }
      const double m = minAngleDeg(q[0], q[1], q[2]);
      s.lowest = std::min(s.lowest, m);
      s.below += m < targetDeg_ ? 1 : 0;
    }
    return s;
  }

  Mesh2& mesh_;
  double targetDeg_;
  std::vector<Mesh2::EdgeHandle> seeds_;
};

struct Survey2 {
  double minDeg = 180.0;
  std::vector<std::pair<double, Tri>> below; // worst first
};

Survey2 survey(const Mesh2& mesh, double targetDeg) {
  Survey2 s;
  for (auto f : mesh.faces()) {
    const auto v = corners(mesh, f);
    const double m = minAngleDeg(pos2(mesh, v[0]), pos2(mesh, v[1]), pos2(mesh, v[2]));
    s.minDeg = std::min(s.minDeg, m);
    if (m < targetDeg)
      s.below.emplace_back(m, key(mesh, f));
  }
  std::sort(s.below.begin(), s.below.end());
  return s;
}

} // namespace

PolishReport2 polish2(Mesh2& mesh, const PolishOptions2& options, const std::atomic<bool>* cancel) {
  const auto start = std::chrono::steady_clock::now();
  auto cancelled = [cancel] { return cancel != nullptr && cancel->load(std::memory_order_relaxed); };
  PolishReport2 report;
  Survey2 s = survey(mesh, options.targetDeg);
  report.minAngleBefore = s.minDeg;
  report.belowTargetBefore = s.below.size();
  Polisher2 polisher(mesh, options.targetDeg);
  for (int round = 0; round < options.rounds && !s.below.empty() && !cancelled(); ++round) {
    ++report.rounds;
    std::size_t changes = 0;
    for (const auto& [angle, tri] : s.below) {
      if (cancelled())
        break;
      for (int vi : tri)
        if (findFace(mesh, tri).is_valid() && polisher.moveBetter(Mesh2::VertexHandle(vi), report.flips)) {
          ++report.moves;
          ++changes;
        }
    }
    s = survey(mesh, options.targetDeg);
    if (changes == 0)
      break;
  }
  report.minAngleAfter = s.minDeg;
  report.belowTargetAfter = s.below.size();
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

} // namespace vdt
