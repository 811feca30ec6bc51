#include "optim/polish/polish3.h"

#include "core/exact/predicates.h"
#include "core/tet/quality3.h"
#include "core/tet/tet_flips.h"
#include "optim/polish/vertex_hill_climb.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <glm/geometric.hpp>
#include <vector>

namespace vdt {
namespace {

using Tet = std::array<VertexId, 4>;

struct Extremes {
  double minDeg = 180.0, maxDeg = 0.0;
};

// What the polish reads of a tet: its smallest dihedral sine (the quality
// it raises) and its extreme angles (the floor it keeps).
struct Grade {
  double sine = 0.0, minDeg = 0.0, maxDeg = 0.0;
};

Grade grade(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  const TetQuality q = tetQuality(a, b, c, d);
  return {q.minSine, q.minDihedralDeg, q.maxDihedralDeg};
}

Grade grade(const TetComplex& mesh, TetId t) {
  const Tet& v = mesh.tetVertices(t);
  return grade(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3]));
}

Tet sorted(Tet t) {
  std::sort(t.begin(), t.end());
  return t;
}

// The live tet with vertex set `key` (sorted), or kNoTet.
TetId findTet(const TetComplex& mesh, const Tet& key, std::vector<TetId>& scratch) {
  mesh.incidentTets(key[0], scratch);
  for (TetId t : scratch)
    if (sorted(mesh.tetVertices(t)) == key)
      return t;
  return kNoTet;
}

// A star's grade (vertex_hill_climb.h): its smallest sine, and how many of
// its tets are below the target. A move must raise the first without raising
// the second (a star whose worst tet cannot get better, one of fixed
// vertices, would otherwise trade its good tets for a sliver's sake).
class Polisher {
public:
  Polisher(TetComplex& mesh, const Extremes& floor, double targetSine)
      : mesh_(mesh), floor_(floor), targetSine_(targetSine) {}

  bool keeps(const Grade& g) const { return g.minDeg >= floor_.minDeg && g.maxDeg <= floor_.maxDeg; }

  // Flips of the faces of the tet `key`, kept when every new tet beats the
  // smaller grade of the two on the face.
  bool flipAway(const Tet& key) {
    const double own =
        grade(mesh_.point(key[0]), mesh_.point(key[1]), mesh_.point(key[2]), mesh_.point(key[3])).sine;
    for (VertexId opposite : key) {
      // Found again each time: an undone flip puts the tet in another slot.
      const TetId t = findTet(mesh_, key, scratch_);
      if (t == kNoTet)
        return false;
      const int i = mesh_.indexOf(t, opposite);
      const TetId n = mesh_.tetNeighbors(t)[i];
      if (!mesh_.isFinite(n))
        continue;
      const double old = std::min(own, grade(mesh_, n).sine);
      const FaceFlip flip = flipFace(mesh_, t, i, created_);
      if (flip.kind == FlipKind::None)
        continue;
      bool better = true;
      for (TetId c : created_) {
        const Grade g = grade(mesh_, c);
        if (!(g.sine > old) || !keeps(g)) {
          better = false;
          break;
        }
      }
      if (better)
        return true;
      undoFaceFlip(mesh_, flip, created_, restored_);
    }
    return false;
  }

  // A move of free vertex v, kept when its star's smallest grade rises.
  bool moveBetter(VertexId v) {
    if (mesh_.isFixed(v))
      return false;
    mesh_.incidentTets(v, star_);
    for (TetId t : star_)
      if (!mesh_.isFinite(t))
        return false; // on the hull (fixed there anyway)
    const glm::dvec3 p0 = mesh_.point(v);
    double length = 0.0;
    glm::dvec3 centroid(0.0);
    std::size_t count = 0;
    for (TetId t : star_)
      for (VertexId w : mesh_.tetVertices(t))
        if (w != v) {
          centroid += mesh_.point(w);
          length += glm::length(mesh_.point(w) - p0);
          ++count;
        }
    if (count == 0)
      return false;
    centroid /= double(count);
    length /= double(count);
    const auto better =
        betterPosition(p0, centroid, length, [&](const glm::dvec3& p) { return starGrade(v, p); });
    if (better)
      mesh_.setPoint(v, *better);
    return better.has_value();
  }

private:
  // v's star with v at p; not valid when a tet is not positive (exact) or
  // one leaves the floor. Leaves v where it was.
  StarGrade starGrade(VertexId v, const glm::dvec3& p) {
    const glm::dvec3 old = mesh_.point(v);
    mesh_.setPoint(v, p);
    StarGrade s;
    for (TetId t : star_) {
      const Tet& tv = mesh_.tetVertices(t);
      const auto& P = mesh_.points();
      if (predicates::orient3d(P[tv[0]], P[tv[1]], P[tv[2]], P[tv[3]]) <= 0) {
        s.valid = false;
        break;
      }
      const Grade g = grade(P[tv[0]], P[tv[1]], P[tv[2]], P[tv[3]]);
      if (!keeps(g)) {
        s.valid = false;
        break;
      }
      s.lowest = std::min(s.lowest, g.sine);
      s.below += g.sine < targetSine_ ? 1 : 0;
    }
    mesh_.setPoint(v, old);
    return s;
  }

  TetComplex& mesh_;
  Extremes floor_;
  double targetSine_;
  std::vector<TetId> scratch_, created_, restored_, star_;
};

struct Survey {
  Extremes extremes;
  std::vector<std::pair<double, Tet>> below; // (sine, sorted vertices), worst first
};

Survey survey(const TetComplex& mesh, double targetSine) {
  Survey s;
  for (TetId t = 0; t < mesh.tetSlots(); ++t) {
    if (!mesh.isFinite(t))
      continue;
    const Grade g = grade(mesh, t);
    s.extremes.minDeg = std::min(s.extremes.minDeg, g.minDeg);
    s.extremes.maxDeg = std::max(s.extremes.maxDeg, g.maxDeg);
    if (g.sine < targetSine)
      s.below.emplace_back(g.sine, sorted(mesh.tetVertices(t)));
  }
  std::sort(s.below.begin(), s.below.end());
  return s;
}

} // namespace

PolishReport3 polish3(TetComplex& mesh, const PolishOptions3& options, const std::atomic<bool>* cancel) {
  const auto start = std::chrono::steady_clock::now();
  auto cancelled = [cancel] { return cancel != nullptr && cancel->load(std::memory_order_relaxed); };
  PolishReport3 report;
  const double targetSine = std::sin(options.targetDeg * 3.14159265358979323846 / 180.0);
  Survey s = survey(mesh, targetSine);
  report.minDihedralBefore = s.extremes.minDeg;
  report.maxDihedralBefore = s.extremes.maxDeg;
  report.belowTargetBefore = s.below.size();
  Polisher polisher(mesh, s.extremes, targetSine);
  std::vector<TetId> scratch;
  for (int round = 0; round < options.rounds && !s.below.empty() && !cancelled(); ++round) {
    ++report.rounds;
    std::size_t changes = 0;
    for (const auto& [sine, key] : s.below) {
      if (cancelled())
        break;
      if (findTet(mesh, key, scratch) == kNoTet)
        continue; // gone with an earlier change
      if (polisher.flipAway(key)) {
        ++report.flips;
        ++changes;
        continue;
      }
      for (VertexId v : key)
        if (findTet(mesh, key, scratch) != kNoTet && polisher.moveBetter(v)) {
          ++report.moves;
          ++changes;
        }
    }
    s = survey(mesh, targetSine);
    if (changes == 0)
      break;
  }
  report.minDihedralAfter = s.extremes.minDeg;
  report.maxDihedralAfter = s.extremes.maxDeg;
  report.belowTargetAfter = s.below.size();
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

} // namespace vdt
