#include "optim/scheme/optimizer3.h"

#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/tet/delaunay3.h"
#include "core/tet/tet_flips.h"
#include "optim/energy/tet_energy.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <utility>

namespace vdt {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Per-vertex cap, as a fraction of the smallest altitude from the vertex in
// its tets: if only it moved, no tet could flatten; the exact check covers
// neighbours moving towards each other.
constexpr double kReach = 0.3;

} // namespace

Optimizer3::Optimizer3(TetComplex mesh, Optimizer3Options options)
    : mesh_(std::move(mesh)), options_(options) {
  if (options_.step <= 0.0)
    options_.step = options_.scheme == Scheme::Thesis ? 1e-3 : 0.1;
  arena_ = options_.threads > 0 ? std::make_unique<tbb::task_arena>(options_.threads)
                                : std::make_unique<tbb::task_arena>();
  soup_ = TetSoup::fromComplex(mesh_);
  pos_ = mesh_.points;
  for (VertexId v = 0; v < mesh_.vertexCount(); ++v)
    if (!mesh_.isBoundary(v) && mesh_.vertexTet[v] != kNoTet)
      interior_.push_back(v);
  arena_->execute([&] { energy_ = MeshEnergy3::energy(soup_, pos_, ws_); });
}

Optimizer3::~Optimizer3() = default;

IterationRecord3 Optimizer3::iterate() {
  IterationRecord3 rec;
  arena_->execute([&] { rec = options_.scheme == Scheme::Fast ? iterateFast() : iterateThesis(); });
  return rec;
}

void Optimizer3::localScales(std::vector<double>& meanEdge, std::vector<double>& reach) const {
  // Per interior vertex (index into interior_), as FastAscent wants them.
  // Each vertex writes only its own entries: parallel and deterministic.
  meanEdge.assign(interior_.size(), 0.0);
  reach.assign(interior_.size(), 0.0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, interior_.size(), 1024), [&](const auto& range) {
    for (std::size_t j = range.begin(); j != range.end(); ++j) {
      const VertexId v = interior_[j];
      double sum = 0.0, minAltitude = std::numeric_limits<double>::infinity();
      const std::uint32_t n = soup_.incStart[v + 1] - soup_.incStart[v];
      for (std::uint32_t i = soup_.incStart[v]; i < soup_.incStart[v + 1]; ++i) {
        const auto& tet = soup_.tets[soup_.incCorner[i] / 4];
        const std::uint32_t k = soup_.incCorner[i] % 4;
        const glm::dvec3& a = pos_[tet[k]];
        const glm::dvec3& b = pos_[tet[(k + 1) % 4]];
        const glm::dvec3& c = pos_[tet[(k + 2) % 4]];
        const glm::dvec3& d = pos_[tet[(k + 3) % 4]];
        sum += glm::length(b - a) + glm::length(c - a) + glm::length(d - a);
        const double sixV = std::abs(glm::dot(b - a, glm::cross(c - a, d - a)));
        const double twiceArea = glm::length(glm::cross(c - b, d - b));
        if (twiceArea > 0.0)
          minAltitude = std::min(minAltitude, sixV / twiceArea);
      }
      meanEdge[j] = n > 0 ? sum / (3.0 * n) : 0.0;
      reach[j] = std::isfinite(minAltitude) ? kReach * minAltitude : 0.0;
    }
  });
}

void Optimizer3::rebuild() {
  // Vertex ids survive: the points are distinct (no tet is flat), so the
  // v-th distinct point is vertex v. The fixed set is the caller's, kept.
  std::vector<std::uint8_t> flags = mesh_.vertexFlags;
  Delaunay3Result dt = delaunay3(mesh_.points);
  mesh_ = std::move(dt.mesh);
  mesh_.vertexFlags = std::move(flags);
}

void Optimizer3::repair(const std::vector<TetId>& seeds, IterationRecord3& rec) {
  if (options_.alwaysRebuild) {
    ++counts_.rebuilds;
    rebuild();
    return;
  }
  const Repair3Stats r = lawsonRepair3(mesh_, seeds, cancel_);
  rec.flips23 += r.flips23;
  rec.flips32 += r.flips32;
  rec.flips44 += r.flips44;
  rec.flips += r.flips23 + r.flips32 + r.flips44;
  counts_.flips23 += r.flips23;
  counts_.flips32 += r.flips32;
  counts_.flips44 += r.flips44;
  if (cancelRequested())
    return;
  if (r.delaunay) {
    ++counts_.flipRepairs;
  } else {
    ++rec.stuckRepairs;
    rec.stuckFaces += r.stuckFaces;
    ++counts_.rebuilds;
    rebuild();
  }
}

IterationRecord3 Optimizer3::iterateFast() {
  const auto start = Clock::now();
  // The complex's side of fastIteration (fast_ascent.h).
  struct Hooks {
    Optimizer3& o;
    double energyGradient(std::vector<glm::dvec3>& grad) {
      return MeshEnergy3::energyGradient(o.soup_, o.pos_, o.ws_, grad);
    }
    double energy(const std::vector<glm::dvec3>& q) { return MeshEnergy3::energy(o.soup_, q, o.ws_); }
    bool positive(const std::vector<glm::dvec3>& q) {
      return MeshEnergy3::allPositive(o.soup_, q, o.cancel_);
    }
    void scales(std::vector<double>& h, std::vector<double>& reach) { o.localScales(h, reach); }
    std::vector<glm::dvec3>& positions() { return o.pos_; }
    bool repair(IterationRecord3& rec) {
      for (VertexId v : o.interior_)
        o.mesh_.points[v] = o.pos_[v];
      o.repair({}, rec);
      if (o.cancelRequested())
        return false;
      const bool changed = rec.flips > 0 || rec.stuckRepairs > 0 || o.options_.alwaysRebuild;
      if (changed)
        o.soup_.updateConnectivity(o.mesh_);
      return changed;
    }
    bool cancelled() const { return o.cancelRequested(); }
  } hooks{*this};
  IterationRecord3 rec = fastIteration<glm::dvec3, IterationRecord3>(ascent_, hooks, interior_, options_.step,
                                                                     options_.tol, converged_);
  if (rec.cancelled)
    return rec;
  ++iteration_;
  energy_ = rec.energy;
  rec.iteration = iteration_;
  rec.seconds = since(start);
  return rec;
}

void Optimizer3::moveVertexThesis(VertexId v, IterationRecord3& rec, VertexStep3* step) {
  // The thesis' scheme: each interior vertex in turn moves by ε along its
  // normalised energy gradient, then Lawson flips around it. A move that
  // would invert a tet is skipped (the thesis moved unconditionally), and
  // when the flips get stuck the complex is rebuilt, so the mesh is valid
  // and Delaunay after every vertex; stuckRepairs counts the thesis' failures.
  std::vector<TetId>& star = thesisStar_;
  if (step) {
    step->vertex = v;
    step->from = step->to = mesh_.points[v];
  }
  auto tick = Clock::now();
  mesh_.incidentTets(v, star);
  glm::dvec3 g(0.0);
  for (TetId t : star) {
    if (mesh_.isGhost(t))
      continue;
    const auto& tv = mesh_.tetVertex[t];
    const auto& P = mesh_.points;
    const TetEnergyGradient eg = tetEnergyGradient(P[tv[0]], P[tv[1]], P[tv[2]], P[tv[3]]);
    g += eg.grad[static_cast<std::size_t>(mesh_.indexOf(t, v))];
  }
  rec.secondsEnergy += since(tick);

  tick = Clock::now();
  const double len = glm::length(g);
  if (!(len > 0.0))
    return;
  const glm::dvec3 old = mesh_.points[v];
  const glm::dvec3 moved = old + (options_.step / len) * g;
  bool ok = true;
  for (TetId t : star) {
    if (mesh_.isGhost(t))
      continue; // an interior vertex has no ghost tet; kept for safety
    std::array<glm::dvec3, 4> q;
    for (int k = 0; k < 4; ++k) {
      const VertexId w = mesh_.tetVertex[t][k];
      q[k] = w == v ? moved : mesh_.points[w];
    }
    if (predicates::orient3d(q[0], q[1], q[2], q[3]) <= 0) {
      ok = false;
      break;
    }
  }
  rec.secondsMove += since(tick);
  if (!ok) {
    ++rec.rejectedMoves;
    ++counts_.rejectedMoves;
    return;
  }
  mesh_.points[v] = moved;
  rec.maxDisplacement = std::max(rec.maxDisplacement, options_.step);
  tick = Clock::now();
  const std::size_t flipsBefore = rec.flips, stuckBefore = rec.stuckRepairs;
  repair(star, rec);
  rec.secondsRepair += since(tick);
  if (step) {
    step->to = moved;
    step->moved = true;
    step->flips = rec.flips - flipsBefore;
    step->rebuilt = rec.stuckRepairs > stuckBefore;
  }
}

IterationRecord3 Optimizer3::finishThesisIteration() {
  IterationRecord3 rec = std::exchange(pending_, IterationRecord3{});
  cursor_ = 0;
  const auto tick = Clock::now();
  soup_ = TetSoup::fromComplex(mesh_);
  pos_ = mesh_.points;
  const double e0 = energy_;
  energy_ = MeshEnergy3::energy(soup_, pos_, ws_);
  rec.secondsEnergy += since(tick);
  rec.seconds += since(tick);
  if (cancelRequested()) { // the energy is meaningless then
    rec.cancelled = true;
    return rec;
  }
  ++iteration_;
  const double rel = std::abs(energy_ - e0) / std::max(std::abs(e0), 1e-300);
  converged_ = rel < options_.tol;
  rec.iteration = iteration_;
  rec.energy = energy_;
  return rec;
}

IterationRecord3 Optimizer3::iterateThesis() {
  // Goes on from where stepVertex() left off, so any mix of vertex steps
  // and iterations visits the vertices in the same order.
  const auto start = Clock::now();
  for (; cursor_ < interior_.size(); ++cursor_) {
    if (cancelRequested()) {
      IterationRecord3 rec = std::exchange(pending_, IterationRecord3{});
      rec.cancelled = true;
      return rec;
    }
    moveVertexThesis(interior_[cursor_], pending_, nullptr);
  }
  pending_.seconds += since(start);
  return finishThesisIteration();
}

VertexStep3 Optimizer3::stepVertex() {
  if (options_.scheme != Scheme::Thesis)
    throw InputError(
        "stepping one vertex needs the thesis scheme; the fast scheme moves all vertices at once");
  VertexStep3 step;
  arena_->execute([&] {
    const auto start = Clock::now();
    if (cursor_ < interior_.size())
      moveVertexThesis(interior_[cursor_++], pending_, &step);
    pending_.seconds += since(start);
    if (cursor_ >= interior_.size()) {
      step.iterationDone = true;
      step.iteration = finishThesisIteration();
    }
  });
  return step;
}

} // namespace vdt
