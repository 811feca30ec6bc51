// Optimizer3's sliver escape (optimizer3.h).
#include "optim/scheme/optimizer3.h"

#include "core/tet/quality3.h"
#include "core/tet/vertex_relocation3.h"
#include "optim/energy/tet_energy.h"
#include "optim/scheme/restarts.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <stdexcept>

namespace vdt {
namespace {

// Trial moves per vertex: fractions of its mean edge length, along the
// star's energy gradient, the six axis directions and a few random ones.
constexpr double kEscapeScales[] = {0.1, 0.25};
constexpr int kRandomDirections = 3;
constexpr int kLocalSteps = 4;
constexpr double kLocalStep = 0.03;

double degrees(double cosine) {
  return std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

void sortUnique(std::vector<VertexId>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

} // namespace

glm::dvec3 Optimizer3::starGradient(VertexId v) const {
  std::vector<TetId> star;
  mesh_.incidentTets(v, star);
  const auto& P = mesh_.points();
  glm::dvec3 g(0.0);
  for (TetId t : star)
    if (mesh_.isFinite(t)) {
      const auto& tv = mesh_.tetVertices(t);
      g += tetEnergyGradient(P[tv[0]], P[tv[1]], P[tv[2]], P[tv[3]])
               .grad[static_cast<std::size_t>(mesh_.indexOf(t, v))];
    }
  return g;
}

Optimizer3::SliverCount Optimizer3::countSlivers(double thresholdDeg, std::vector<VertexId>* vertices) const {
  SliverCount count;
  const auto& P = mesh_.points();
  for (TetId t = 0; t < mesh_.tetSlots(); ++t) {
    if (!mesh_.isFinite(t))
      continue;
    const auto& tv = mesh_.tetVertices(t);
    if (tetQuality(P[tv[0]], P[tv[1]], P[tv[2]], P[tv[3]]).minDihedralDeg >= thresholdDeg)
      continue;
    bool interior = true, movable = false;
    for (VertexId v : tv) {
      interior = interior && !mesh_.isOnHull(v);
      movable = movable || isInterior(v);
      if (vertices && isInterior(v))
        vertices->push_back(v);
    }
    count.interior += interior ? 1 : 0;
    count.movable += movable ? 1 : 0;
  }
  return count;
}

Optimizer3::Neighbourhood Optimizer3::neighbourhood(std::span<const VertexId> around,
                                                    double thresholdDeg) const {
  std::vector<TetId> tets, star;
  for (VertexId v : around) {
    mesh_.incidentTets(v, star);
    tets.insert(tets.end(), star.begin(), star.end());
  }
  std::sort(tets.begin(), tets.end());
  tets.erase(std::unique(tets.begin(), tets.end()), tets.end());
  Neighbourhood n;
  const auto& P = mesh_.points();
  for (TetId t : tets) {
    if (!mesh_.isFinite(t))
      continue;
    const auto& tv = mesh_.tetVertices(t);
    n.energy += tetEnergy(P[tv[0]], P[tv[1]], P[tv[2]], P[tv[3]]);
    const TetQuality q = tetQuality(P[tv[0]], P[tv[1]], P[tv[2]], P[tv[3]]);
    n.minDihedralDeg = std::min(n.minDihedralDeg, q.minDihedralDeg);
    n.maxDihedralDeg = std::max(n.maxDihedralDeg, q.maxDihedralDeg);
    n.slivers += q.minDihedralDeg < thresholdDeg ? 1 : 0;
  }
  return n;
}

// Every tet a relocation of v changes has all its vertices among v, its
// link before and its link after (removal replaces v's star by tets of its
// old link; insertion replaces a cavity whose vertices are all on the new
// link). So the total energy changes by the difference of the sums over the
// tets around those vertices, after and before: exact, and local. Moving v
// back gives the same Delaunay complex (unique under the perturbation).
bool Optimizer3::escapeVertex(VertexId v, const EscapeOptions3& options, std::uint64_t seed,
                              EscapeReport3& report) {
  const glm::dvec3 x = mesh_.point(v);
  std::vector<VertexId> oldLink, newLink, around;
  mesh_.adjacentVertices(v, oldLink);
  double h = 0.0;
  for (VertexId w : oldLink)
    h += glm::length(mesh_.point(w) - x);
  if (oldLink.empty() || !(h > 0.0))
    return false;
  h /= static_cast<double>(oldLink.size());

  std::vector<glm::dvec3> directions;
  std::vector<TetId> star;
  mesh_.incidentTets(v, star);
  const auto& P = mesh_.points();
  for (TetId t : star) {
    // A sliver of the star: away from its face opposite v, the way that
    // gives it height.
    if (!mesh_.isFinite(t))
      continue;
    const auto& tv = mesh_.tetVertices(t);
    if (tetQuality(P[tv[0]], P[tv[1]], P[tv[2]], P[tv[3]]).minDihedralDeg >= options.thresholdDeg)
      continue;
    const int i = mesh_.indexOf(t, v);
    const glm::dvec3 &a = P[tv[(i + 1) % 4]], &b = P[tv[(i + 2) % 4]], &c = P[tv[(i + 3) % 4]];
    const glm::dvec3 n = glm::cross(b - a, c - a);
    if (glm::length(n) > 0.0)
      directions.push_back(glm::normalize(glm::dot(n, x - a) >= 0.0 ? n : -n));
  }
  if (const glm::dvec3 g = starGradient(v); glm::length(g) > 0.0)
    directions.push_back(glm::normalize(g));
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {1.0, -1.0}) {
      glm::dvec3 d(0.0);
      d[axis] = sign;
      directions.push_back(d);
    }
  RestartRandom random(seed);
  for (int k = 0; k < kRandomDirections; ++k)
    directions.push_back(glm::normalize(random.inBall<glm::dvec3>() + glm::dvec3(1e-12)));

  const bool keepWorst = options_.keepWorst;
  const double floorMin = keepWorst ? degrees(floor_.cosMinDihedral) : 0.0;
  const double floorMax = keepWorst ? degrees(floor_.cosMaxDihedral) : 180.0;
  bool found = false;
  glm::dvec3 bestTo(0.0);
  double bestGain = 0.0;
  std::size_t bestSlivers = 0;
  for (double scale : kEscapeScales)
    for (const glm::dvec3& d : directions) {
      if (report.movesTried >= options.maxTrials)
        break;
      ++report.movesTried;
      glm::dvec3 to = x + (scale * h) * d;
      if (!relocateVertex(mesh_, v, to))
        continue;
      // A few steps of v's own ascent from there: the move alone rarely
      // raises the energy (the ascent stopped at a maximum), the maximum of
      // the new connectivity may.
      for (int k = 0; k < kLocalSteps; ++k) {
        const glm::dvec3 g = starGradient(v);
        if (!(glm::length(g) > 0.0))
          break;
        const glm::dvec3 next = to + (kLocalStep * h) * glm::normalize(g);
        if (!relocateVertex(mesh_, v, next))
          break;
        to = next;
      }
      mesh_.adjacentVertices(v, newLink);
      around.assign(1, v);
      around.insert(around.end(), oldLink.begin(), oldLink.end());
      around.insert(around.end(), newLink.begin(), newLink.end());
      sortUnique(around);
      const Neighbourhood after = neighbourhood(around, options.thresholdDeg);
      if (!relocateVertex(mesh_, v, x))
        throw std::logic_error("sliver escape: vertex " + std::to_string(v) + " cannot move back");
      const Neighbourhood before = neighbourhood(around, options.thresholdDeg);
      const double gain = after.energy - before.energy;
      const bool worstKept = after.minDihedralDeg >= std::min(floorMin, before.minDihedralDeg) &&
                             after.maxDihedralDeg <= std::max(floorMax, before.maxDihedralDeg);
      // Rounding of the local sums is ~1e-16 of them: ask for more.
      if (!(gain > 1e-13 * before.energy) || !worstKept || after.slivers >= before.slivers)
        continue;
      if (!found || after.slivers < bestSlivers || (after.slivers == bestSlivers && gain > bestGain)) {
        found = true;
        bestTo = to;
        bestGain = gain;
        bestSlivers = after.slivers;
      }
    }
  if (!found)
    return false;
  if (!relocateVertex(mesh_, v, bestTo))
    throw std::logic_error("sliver escape: vertex " + std::to_string(v) + " cannot move to its best trial");
  ++report.movesAccepted;
  return true;
}

EscapeReport3 Optimizer3::escapeSlivers(const EscapeOptions3& options) {
  const auto start = Clock::now();
  EscapeReport3 report;
  report.energyBefore = report.energyAfter = energy_;
  SliverCount count = countSlivers(options.thresholdDeg, nullptr);
  report.interiorSliversBefore = report.interiorSliversAfter = count.interior;
  report.movableSliversBefore = report.movableSliversAfter = count.movable;
  if (mesh_.isDomain())
    return report;
  report.ran = true;
  arena_->execute([&] {
    for (int round = 0; round < options.rounds && count.movable > 0; ++round) {
      std::vector<VertexId> vertices;
      countSlivers(options.thresholdDeg, &vertices);
      sortUnique(vertices);
      std::size_t accepted = 0;
      for (VertexId v : vertices) {
        if (report.movesTried >= options.maxTrials)
          break;
        const std::uint64_t seed = (static_cast<std::uint64_t>(round) << 32) ^ v;
        accepted += escapeVertex(v, options, seed, report) ? 1 : 0;
      }
      count = countSlivers(options.thresholdDeg, nullptr);
      if (accepted == 0)
        break;
    }
  });
  adoptChangedMesh();
  report.interiorSliversAfter = count.interior;
  report.movableSliversAfter = count.movable;
  report.energyAfter = energy_;
  report.seconds = since(start);
  return report;
}

} // namespace vdt
