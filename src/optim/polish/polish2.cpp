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
#include <functional>
#include <glm/geometric.hpp>
#include <vector>

namespace vdt {
namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;
constexpr double kThroughFlipsWithinDeg = 1.0; // of the smallest angle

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

  // A move whose worth shows only after its flips. A vertex of degree 3 is
  // at best at 120° in each of its triangles, and it loses them only when an
  // edge of its link flips, which its star's angles alone never favour. So:
  // towards the midpoint of one link edge, the flips that follow, then to
  // the centroid of its new neighbours and the flips again; kept when the
  // smallest angle of the triangles around every vertex involved rose.
  bool moveThroughFlips(Mesh2::VertexHandle v, std::size_t& flips) {
    if (isFixedVertex(mesh_, v))
      return false;
    const glm::dvec2 p0 = pos2(mesh_, v);
    std::vector<glm::dvec2> targets;
    for (auto h : mesh_.voh_range(v)) {
      if (!mesh_.face_handle(h).is_valid())
        continue;
      const auto n = mesh_.next_halfedge_handle(h);
      const glm::dvec2 mid =
          0.5 * (pos2(mesh_, mesh_.to_vertex_handle(h)) + pos2(mesh_, mesh_.to_vertex_handle(n)));
      for (double f : {0.6, 0.9})
        targets.push_back(p0 + f * (mid - p0));
    }
    return firstBetter(v, targets, flips);
  }

  // The same for a triangle whose own vertices cannot help it (a hull
  // vertex with only two triangles cannot gain a neighbour by its own
  // moves): the free vertex across one of its edges, towards its centroid,
  // until that edge flips and the triangle's corner gets it as a neighbour.
  bool moveIntoTriangle(Mesh2::FaceHandle f, std::size_t& flips) {
    const auto c = corners(mesh_, f);
    const glm::dvec2 centroid = (pos2(mesh_, c[0]) + pos2(mesh_, c[1]) + pos2(mesh_, c[2])) / 3.0;
    // Gathered first: a trial undone gives back the same triangles, not
    // necessarily under the same halfedges.
    std::vector<Mesh2::VertexHandle> across;
    for (auto h : mesh_.fh_range(f)) {
      const auto o = mesh_.opposite_halfedge_handle(h);
      if (mesh_.is_boundary(o))
        continue;
      const auto w = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(o));
      if (!isFixedVertex(mesh_, w))
        across.push_back(w);
    }
    for (const auto w : across) {
      const glm::dvec2 p0 = pos2(mesh_, w);
      std::vector<glm::dvec2> targets;
      for (double t : {0.4, 0.7, 0.9})
        targets.push_back(p0 + t * (centroid - p0));
      if (firstBetter(w, targets, flips))
        return true;
    }
    return false;
  }

private:
  // Tries v at each target in turn (tryMove: with its flips), undoing each
  // (the flips in reverse order give back the same triangulation, then the
  // position), and makes the first that raised the smallest angle of the
  // triangles around every vertex involved.
  bool firstBetter(Mesh2::VertexHandle v, const std::vector<glm::dvec2>& targets, std::size_t& flips) {
    const glm::dvec2 p0 = pos2(mesh_, v);
    for (const glm::dvec2& p : targets) {
      std::vector<int> flipped;
      std::vector<Mesh2::VertexHandle> touched;
      if (!tryMove(v, p, flipped, touched))
        continue;
      const double after = lowestAround(touched);
      for (auto it = flipped.rbegin(); it != flipped.rend(); ++it)
        flipEdge(mesh_, mesh_.edge_handle(*it));
      mesh_.set_point(v, Mesh2::Point(p0.x, p0.y, 0.0));
      if (after > lowestAround(touched)) {
        tryMove(v, p, flipped, touched);
        flips += flipped.size();
        return true;
      }
    }
    return false;
  }

private:
  // v to p and on to its new neighbours' centroid, each where its triangles
  // stay positive (exact), with Lawson flips after each; false (nothing
  // done) when p itself would invert one.
  bool tryMove(Mesh2::VertexHandle v, const glm::dvec2& p, std::vector<int>& flipped,
               std::vector<Mesh2::VertexHandle>& touched) {
    flipped.clear();
    touched.assign(1, v);
    if (!starGrade(v, p).valid)
      return false;
    for (auto w : mesh_.vv_range(v))
      touched.push_back(w);
    auto moveAndFlip = [&](const glm::dvec2& q) {
      mesh_.set_point(v, Mesh2::Point(q.x, q.y, 0.0));
      seeds_.clear();
      for (auto f : mesh_.vf_range(v))
        for (auto e : mesh_.fe_range(f))
          seeds_.push_back(e);
      const Repair2Stats r = lawsonRepair2(mesh_, seeds_);
      for (int e : r.flippedEdges) {
        flipped.push_back(e);
        const auto h = mesh_.halfedge_handle(mesh_.edge_handle(e), 0);
        for (auto g : {h, mesh_.opposite_halfedge_handle(h)}) {
          touched.push_back(mesh_.to_vertex_handle(g));
          touched.push_back(mesh_.to_vertex_handle(mesh_.next_halfedge_handle(g)));
        }
      }
    };
    moveAndFlip(p);
    glm::dvec2 centroid(0.0);
    int count = 0;
    for (auto w : mesh_.vv_range(v)) {
      centroid += pos2(mesh_, w);
      ++count;
    }
    centroid /= double(count);
    if (starGrade(v, centroid).valid)
      moveAndFlip(centroid);
    for (auto w : mesh_.vv_range(v))
      touched.push_back(w);
    return true;
  }

  // The smallest angle of the triangles around the given vertices.
  double lowestAround(const std::vector<Mesh2::VertexHandle>& vertices) {
    faces_.clear();
    for (auto w : vertices)
      for (auto f : mesh_.vf_range(w))
        faces_.push_back(f.idx());
    std::sort(faces_.begin(), faces_.end());
    faces_.erase(std::unique(faces_.begin(), faces_.end()), faces_.end());
    double lowest = 180.0;
    for (int fi : faces_) {
      const auto c = corners(mesh_, Mesh2::FaceHandle(fi));
      lowest = std::min(lowest, minAngleDeg(pos2(mesh_, c[0]), pos2(mesh_, c[1]), pos2(mesh_, c[2])));
    }
    return lowest;
  }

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
  std::vector<int> faces_;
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

namespace {

// One target's passes: the worst triangles below it first, while a pass
// changes something.
void polishTo(Mesh2& mesh, double targetDeg, int rounds, bool allowThroughFlips, PolishReport2& report,
              const std::function<bool()>& cancelled) {
  Survey2 s = survey(mesh, targetDeg);
  Polisher2 polisher(mesh, targetDeg);
  for (int round = 0; round < rounds && !s.below.empty() && !cancelled(); ++round) {
    ++report.rounds;
    std::size_t changes = 0;
    for (const auto& [angle, tri] : s.below) {
      if (cancelled())
        break;
      // The moves through flips cost a dozen trial repairs: only for the
      // triangles that decide the worst angle.
      const bool throughFlips = allowThroughFlips && angle < s.minDeg + kThroughFlipsWithinDeg;
      bool moved = false;
      for (int vi : tri)
        if (findFace(mesh, tri).is_valid() &&
            (polisher.moveBetter(Mesh2::VertexHandle(vi), report.flips) ||
             (throughFlips && polisher.moveThroughFlips(Mesh2::VertexHandle(vi), report.flips)))) {
          ++report.moves;
          ++changes;
          moved = true;
        }
      if (const auto f = findFace(mesh, tri);
          throughFlips && !moved && f.is_valid() && polisher.moveIntoTriangle(f, report.flips)) {
        ++report.moves;
        ++changes;
      }
    }
    s = survey(mesh, targetDeg);
    if (changes == 0)
      break;
  }
}

} // namespace

PolishReport2 polish2(Mesh2& mesh, const PolishOptions2& options, const std::atomic<bool>* cancel) {
  const auto start = std::chrono::steady_clock::now();
  const std::function<bool()> cancelled = [cancel] {
    return cancel != nullptr && cancel->load(std::memory_order_relaxed);
  };
  PolishReport2 report;
  const Survey2 first = survey(mesh, options.targetDeg);
  report.minAngleBefore = first.minDeg;
  report.belowTargetBefore = first.below.size();
  polishTo(mesh, options.targetDeg, options.rounds, options.throughFlips, report, cancelled);
  Survey2 now = survey(mesh, options.targetDeg);
  report.lastTargetDeg = options.targetDeg;
  // The ladder: only where the first target left next to nothing below it
  // (where it left many, they are held by fixed vertices, and the rungs only
  // churn the bulk). It climbs on a copy, kept when it raised the smallest
  // angle without leaving more triangles below the first target (a rung may
  // put some below it on the way: no rung lowers the smallest angle).
  const std::size_t few = std::max<std::size_t>(4, mesh.n_faces() / 1000);
  if (now.below.size() <= few && options.raiseToDeg >= options.targetDeg + 1.0 && !cancelled()) {
    Mesh2 trial = mesh;
    double lowest = now.minDeg, reached = options.targetDeg;
    int idle = 0;
    for (double target = options.targetDeg + 1.0; target <= options.raiseToDeg && idle < 3 && !cancelled();
         target += 1.0) {
      polishTo(trial, target, options.rounds, options.throughFlips, report, cancelled);
      const double m = survey(trial, target).minDeg;
      idle = m > lowest ? 0 : idle + 1;
      if (m > lowest)
        reached = target;
      lowest = std::max(lowest, m);
    }
    Survey2 climbed = survey(trial, options.targetDeg);
    if (climbed.minDeg > now.minDeg && climbed.below.size() <= now.below.size()) {
      mesh = trial;
      now = std::move(climbed);
      report.lastTargetDeg = reached;
    }
  }
  const Survey2 last = survey(mesh, options.targetDeg);
  report.minAngleAfter = last.minDeg;
  report.belowTargetAfter = last.below.size();
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

} // namespace vdt
