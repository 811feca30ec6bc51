#include "optim/scheme/optimizer2.h"

#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/tri/flips2.h"
#include "optim/energy/triangle_energy.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

namespace vdt {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Per-vertex cap, as a fraction of the smallest altitude among the vertex's
// triangles: if every vertex keeps within it, no triangle can flatten (up to
// obtuse-angle slack, which the exact inversion check covers).
constexpr double kReach = 0.3;

} // namespace

Scheme parseScheme(const std::string& name) {
  if (name == "fast")
    return Scheme::Fast;
  if (name == "thesis")
    return Scheme::Thesis;
  throw InputError("unknown scheme '" + name + "' (expected fast or thesis)");
}

Optimizer2::Optimizer2(Mesh2 mesh, Optimizer2Options options) : mesh_(std::move(mesh)), options_(options) {
  if (options_.step <= 0.0)
    options_.step = options_.scheme == Scheme::Thesis ? 1e-3 : 0.1;
  arena_ = options_.threads > 0 ? std::make_unique<tbb::task_arena>(options_.threads)
                                : std::make_unique<tbb::task_arena>();
  soup_ = TriangleSoup::fromMesh(mesh_);
  for (std::uint32_t v = 0; v < soup_.numVertices(); ++v)
    if (!soup_.fixed[v])
      interior_.push_back(v);
  arena_->execute([&] { energy_ = MeshEnergy2::energy(soup_, soup_.pos, ws_); });
}

Optimizer2::~Optimizer2() = default;

IterationRecord2 Optimizer2::iterate() {
  IterationRecord2 rec;
  arena_->execute([&] { rec = options_.scheme == Scheme::Fast ? iterateFast() : iterateThesis(); });
  return rec;
}

void Optimizer2::localScales(std::vector<double>& meanEdge, std::vector<double>& reach) const {
  meanEdge.assign(soup_.numVertices(), 0.0);
  reach.assign(soup_.numVertices(), 0.0);
  for (std::uint32_t v : interior_) {
    double sum = 0.0, minAltitude = std::numeric_limits<double>::infinity();
    const std::uint32_t n = soup_.incStart[v + 1] - soup_.incStart[v];
    for (std::uint32_t i = soup_.incStart[v]; i < soup_.incStart[v + 1]; ++i) {
      const auto& tri = soup_.tris[soup_.incCorner[i] / 3];
      const glm::dvec2 &a = soup_.pos[tri[0]], &b = soup_.pos[tri[1]], &c = soup_.pos[tri[2]];
      const double lab = glm::length(b - a), lbc = glm::length(c - b), lca = glm::length(a - c);
      const double area2 = std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
      minAltitude = std::min(minAltitude, area2 / std::max({lab, lbc, lca}));
      const std::uint32_t k = soup_.incCorner[i] % 3;
      sum += k == 0 ? lab + lca : k == 1 ? lab + lbc : lbc + lca; // the two edges at v
    }
    meanEdge[v] = n > 0 ? sum / (2.0 * n) : 0.0;
    reach[v] = kReach * minAltitude;
  }
}

void Optimizer2::writeBack() {
  for (std::uint32_t v : interior_) {
    const auto& p = soup_.pos[v];
    mesh_.set_point(Mesh2::VertexHandle(static_cast<int>(v)), {p.x, p.y, 0.0});
  }
}

IterationRecord2 Optimizer2::iterateFast() {
  const auto start = Clock::now();
  // The mesh's side of fastIteration (fast_ascent.h).
  struct Hooks {
    Optimizer2& o;
    double energyGradient(std::vector<glm::dvec2>& grad) {
      return MeshEnergy2::energyGradient(o.soup_, o.soup_.pos, o.ws_, grad);
    }
    double energy(const std::vector<glm::dvec2>& q) { return MeshEnergy2::energy(o.soup_, q, o.ws_); }
    bool positive(const std::vector<glm::dvec2>& q) {
      return MeshEnergy2::allPositive(o.soup_, q, o.cancel_);
    }
    void scales(std::vector<double>& h, std::vector<double>& reach) {
      std::vector<double> hv, rv;
      o.localScales(hv, rv);
      h.resize(o.interior_.size());
      reach.resize(o.interior_.size());
      for (std::size_t i = 0; i < o.interior_.size(); ++i) {
        h[i] = hv[o.interior_[i]];
        reach[i] = rv[o.interior_[i]];
      }
    }
    std::vector<glm::dvec2>& positions() { return o.soup_.pos; }
    bool repair(IterationRecord2& rec) {
      o.writeBack();
      const std::vector<Mesh2::EdgeHandle> illegal = illegalEdges(o.mesh_, o.cancel_);
      if (o.cancelRequested())
        return false;
      Repair2Stats flips = lawsonRepair2(o.mesh_, illegal);
      if (flips.flips > 0)
        o.soup_.updateConnectivity(o.mesh_);
      rec.flips = flips.flips;
      rec.flippedEdges = std::move(flips.flippedEdges);
      return flips.flips > 0;
    }
    bool cancelled() const { return o.cancelRequested(); }
  } hooks{*this};
  IterationRecord2 rec = fastIteration<glm::dvec2, IterationRecord2>(ascent_, hooks, interior_, options_.step,
                                                                     options_.tol, converged_);
  if (rec.cancelled)
    return rec;
  ++iteration_;
  energy_ = rec.energy;
  rec.iteration = iteration_;
  rec.seconds = since(start);
  return rec;
}

bool Optimizer2::moveVertexThesis(std::uint32_t vi, IterationRecord2& rec, VertexStep2* step) {
  const Mesh2::VertexHandle v(static_cast<int>(vi));
  auto tick = Clock::now();
  glm::dvec2 g(0.0);
  for (auto fh : mesh_.vf_range(v)) {
    glm::dvec2 p[3];
    int k = 0, self = 0;
    for (auto u : mesh_.fv_range(fh)) {
      if (u == v)
        self = k;
      p[k++] = pos2(mesh_, u);
    }
    g += triangleEnergyGradient(p[0], p[1], p[2]).grad[static_cast<std::size_t>(self)];
  }
  rec.secondsEnergy += since(tick);

  tick = Clock::now();
  const double len = glm::length(g);
  const glm::dvec2 old = pos2(mesh_, v);
  if (step) {
    step->vertex = static_cast<int>(vi);
    step->from = step->to = old;
  }
  if (!(len > 0.0))
    return false;
  const glm::dvec2 moved = old + (options_.step / len) * g;
  // The thesis moves unconditionally; a move that would invert a triangle
  // is skipped here so the mesh stays valid (counted in rejectedMoves).
  bool ok = true;
  for (auto fh : mesh_.vf_range(v)) {
    glm::dvec2 p[3];
    int k = 0;
    for (auto u : mesh_.fv_range(fh))
      p[k++] = u == v ? moved : pos2(mesh_, u);
    if (predicates::orient2d(p[0], p[1], p[2]) <= 0)
      ok = false;
  }
  rec.secondsMove += since(tick);
  if (!ok) {
    ++rec.rejectedMoves;
    return false;
  }
  mesh_.set_point(v, {moved.x, moved.y, 0.0});
  rec.maxDisplacement = std::max(rec.maxDisplacement, options_.step);

  tick = Clock::now();
  std::vector<Mesh2::EdgeHandle> seeds;
  for (auto fh : mesh_.vf_range(v))
    for (auto e : mesh_.fe_range(fh))
      seeds.push_back(e);
  Repair2Stats flips = lawsonRepair2(mesh_, seeds);
  rec.flips += flips.flips;
  rec.flippedEdges.insert(rec.flippedEdges.end(), flips.flippedEdges.begin(), flips.flippedEdges.end());
  rec.secondsRepair += since(tick);
  if (step) {
    step->to = moved;
    step->moved = true;
    step->flippedEdges = std::move(flips.flippedEdges);
  }
  return true;
}

IterationRecord2 Optimizer2::finishThesisIteration() {
  IterationRecord2 rec = std::move(pending_);
  pending_ = {};
  const auto tick = Clock::now();
  soup_ = TriangleSoup::fromMesh(mesh_);
  const double e0 = energy_;
  energy_ = MeshEnergy2::energy(soup_, soup_.pos, ws_);
  rec.secondsEnergy += since(tick);
  if (cancelRequested()) { // the energy is meaningless then
    rec.cancelled = true;
    return rec;
  }
  ++iteration_;
  const double rel = std::abs(energy_ - e0) / std::max(std::abs(e0), 1e-300);
  converged_ = rel < options_.tol;
  rec.iteration = iteration_;
  rec.energy = energy_;
  rec.seconds += since(tick);
  cursor_ = 0;
  return rec;
}

IterationRecord2 Optimizer2::iterateThesis() {
  // Goes on from where stepVertex() left off, so any mix of vertex steps
  // and iterations visits the vertices in the same order.
  const auto start = Clock::now();
  for (; cursor_ < interior_.size(); ++cursor_) {
    if (cancelRequested()) {
      IterationRecord2 rec = std::move(pending_);
      pending_ = {};
      rec.cancelled = true;
      return rec;
    }
    moveVertexThesis(interior_[cursor_], pending_, nullptr);
  }
  pending_.seconds += since(start);
  return finishThesisIteration();
}

VertexStep2 Optimizer2::stepVertex() {
  if (options_.scheme != Scheme::Thesis)
    throw InputError(
        "stepping one vertex needs the thesis scheme; the fast scheme moves all vertices at once");
  VertexStep2 step;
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
