#include "optim/scheme/optimizer2.h"

#include "optim/scheme/optimizer_base_impl.h"

#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/tri/constraints2.h"
#include "core/tri/flips2.h"
#include "optim/energy/corner_incidence.h"
#include "optim/energy/parallel_blocks.h"
#include "optim/energy/triangle_energy.h"
#include "optim/scheme/boundary_curve2.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <string>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace vdt {
namespace {

// --boundary slide in 2D: a boundary vertex slides along its side when its
// two boundary neighbours are exactly collinear with it, on either side of
// it, and no constrained edge but its boundary edges meets it (a region
// interface stays where it ends). Corners (and every vertex of a curved
// boundary's polygon) stay.
// Turning by more than this between two boundary edges makes a corner (the
// 3D slide's feature angle, kFeatureDeg there).
constexpr double kCornerDeg = 30.0;

SlideDirections<glm::dvec2> along(const glm::dvec2& t) {
  SlideDirections<glm::dvec2> d;
  d.count = 1;
  d.basis[0] = t;
  return d;
}

void findSliders2(const Mesh2& mesh, bool curvedToo, BoundarySlide<glm::dvec2>& slide, BoundaryCurve2& curve,
                  std::vector<std::uint32_t>& curved) {
  for (auto v : mesh.vertices()) {
    if (!mesh.is_boundary(v))
      continue;
    int outgoing = 0;
    Mesh2::HalfedgeHandle out;
    bool interface = false;
    for (auto h : mesh.voh_range(v)) {
      if (mesh.is_boundary(h)) {
        ++outgoing;
        out = h;
      }
      const auto e = mesh.edge_handle(h);
      if (isConstrained(mesh, e) && !mesh.is_boundary(e))
        interface = true;
    }
    if (outgoing != 1 || interface)
      continue; // a vertex where two boundary loops touch, or an interface's end
    const glm::dvec2 p = pos2(mesh, v);
    const glm::dvec2 next = pos2(mesh, mesh.to_vertex_handle(out));
    const glm::dvec2 prev = pos2(mesh, mesh.from_vertex_handle(mesh.prev_halfedge_handle(out)));
    if (predicates::orient2d(prev, p, next) != 0 || glm::dot(prev - p, next - p) >= 0.0) {
      const auto vi = static_cast<std::uint32_t>(v.idx());
      if (curvedToo && curve.smoothAt(vi, kCornerDeg)) { // on the smooth curve
        curve.track(vi);
        slide.add(vi, along(curve.tangent(vi)), mesh.n_vertices());
        curved.push_back(vi);
      }
      continue;
    }
    SlideDirections<glm::dvec2> d;
    d.count = 1;
    d.basis[0] = glm::normalize(next - prev);
    slide.add(static_cast<std::uint32_t>(v.idx()), d, mesh.n_vertices());
  }
}

} // namespace

Optimizer2::Optimizer2(Mesh2 mesh, Optimizer2Options options) : OptimizerBase(std::move(mesh), options) {
  soup_ = TriangleSoup::fromMesh(mesh_);
  for (std::uint32_t v = 0; v < soup_.numVertices(); ++v)
    if (!soup_.fixed[v])
      interior_.push_back(v);
  if (options_.slideBoundary && options_.scheme == Scheme::Fast && options_.energy == Energy::Hyperbolic) {
    if (options_.slideCurved)
      curve_ = BoundaryCurve2(mesh_);
    findSliders2(mesh_, options_.slideCurved, slide_, curve_, curved_);
    interior_.insert(interior_.end(), slide_.vertices().begin(), slide_.vertices().end());
    chordBound_.assign(curved_.empty() ? 0 : soup_.numVertices(), 0.0);
    for (std::uint32_t v : curved_)
      for (auto h : mesh_.voh_range(Mesh2::VertexHandle(static_cast<int>(v))))
        if (mesh_.is_boundary(h)) {
          const auto next = static_cast<std::uint32_t>(mesh_.to_vertex_handle(h).idx());
          const auto prev =
              static_cast<std::uint32_t>(mesh_.from_vertex_handle(mesh_.prev_halfedge_handle(h)).idx());
          curvedNeighbours_.push_back({prev, next});
          for (std::uint32_t w : {prev, next})
            chordBound_[v] = std::max(chordBound_[v], chordDeviation(v, soup_.pos[v], soup_.pos[w]));
          break;
        }
  }
  arena_->execute([&] {
    energy_ = MeshEnergy2::energy(soup_, soup_.pos, ws_);
    floor_ = QualityFloor2::of(soup_, soup_.pos);
  });
}

void Optimizer2::checkMesh(const Mesh2& mesh) {
  if (mesh.n_faces() == 0)
    throw InputError("the mesh has no triangles");
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
      throw InputError("vertex " + std::to_string(v.idx()) + " has a coordinate that is not a finite number");
  }
}

Optimizer2::~Optimizer2() = default;

// How many interior vertices ahead localScales asks for their triangles' values.
constexpr std::size_t kScalePrefetch = 4;

void Optimizer2::localScales(std::vector<double>& meanEdge, std::vector<double>& reach) const {
  // Per interior vertex (index into interior_), as FastAscent wants them.
  // First per triangle its side lengths and smallest altitude (each
  // triangle's points read once, not once per corner), then per vertex over
  // its corners in incidence order: the same expressions in the same order
  // as per corner, so the same values bit for bit. Each entry is written by
  // one task: parallel and deterministic.
  scaleScratch_.resize(soup_.tris.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, soup_.tris.size(), 2048), [&](const auto& range) {
    for (std::size_t t = range.begin(); t != range.end(); ++t) {
      if (t + kCornerPrefetch < soup_.tris.size())
        prefetchCorners(soup_.tris[t + kCornerPrefetch], soup_.pos.data());
      const auto& tri = soup_.tris[t];
      const glm::dvec2 &a = soup_.pos[tri[0]], &b = soup_.pos[tri[1]], &c = soup_.pos[tri[2]];
      const double lab = glm::length(b - a), lbc = glm::length(c - b), lca = glm::length(a - c);
      const double area2 = std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
      scaleScratch_[t] = {lab, lbc, lca, area2 / std::max({lab, lbc, lca})};
    }
  });
  meanEdge.assign(interior_.size(), 0.0);
  reach.assign(interior_.size(), 0.0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, interior_.size(), 2048), [&](const auto& range) {
    for (std::size_t j = range.begin(); j != range.end(); ++j) {
      if (j + kScalePrefetch < interior_.size()) { // its triangles' values lie anywhere in the scratch
        const std::uint32_t ahead = interior_[j + kScalePrefetch];
        for (std::uint32_t i = soup_.incStart[ahead]; i < soup_.incStart[ahead + 1]; ++i)
          __builtin_prefetch(&scaleScratch_[soup_.incCorner[i] / 3]);
      }
      const std::uint32_t v = interior_[j];
      double sum = 0.0, minAltitude = std::numeric_limits<double>::infinity();
      const std::uint32_t n = soup_.incStart[v + 1] - soup_.incStart[v];
      for (std::uint32_t i = soup_.incStart[v]; i < soup_.incStart[v + 1]; ++i) {
        const auto& [lab, lbc, lca, altitude] = scaleScratch_[soup_.incCorner[i] / 3];
        minAltitude = std::min(minAltitude, altitude);
        const std::uint32_t k = soup_.incCorner[i] % 3;
        sum += k == 0 ? lab + lca : k == 1 ? lab + lbc : lbc + lca; // the two edges at v
      }
      meanEdge[j] = n > 0 ? sum / (2.0 * n) : 0.0;
      reach[j] = kReachOfAltitude * minAltitude;
    }
  });
}

double Optimizer2::chordDeviation(std::uint32_t v, const glm::dvec2& a, const glm::dvec2& b) const {
  const glm::dvec2 mid = 0.5 * (a + b);
  return glm::length(curve_.lift(v, mid) - mid);
}

void Optimizer2::chordsTooFar(const std::vector<glm::dvec2>& q, std::vector<std::uint32_t>& out) const {
  for (std::size_t k = 0; k < curved_.size(); ++k) {
    const std::uint32_t v = curved_[k];
    for (std::uint32_t w : curvedNeighbours_[k]) {
      if (q[v] == soup_.pos[v] && q[w] == soup_.pos[w])
        continue; // the chord as it was, within the bound
      if (chordDeviation(v, q[v], q[w]) > std::max(chordBound_[v], chordBound_[w])) {
        out.push_back(v);
        out.push_back(w); // held too if it slides (a corner is fixed anyway)
      }
    }
  }
}

void Optimizer2::settleCurved() {
  for (std::uint32_t v : curved_) {
    curve_.settle(v, soup_.pos[v]);
    slide_.setDirections(v, along(curve_.tangent(v)));
  }
}

void Optimizer2::writeBack() {
  for (std::uint32_t v : interior_) {
    const auto& p = soup_.pos[v];
    mesh_.set_point(Mesh2::VertexHandle(static_cast<int>(v)), {p.x, p.y, 0.0});
  }
}

// The mesh's side of fastIteration (fast_ascent.h).
struct Optimizer2::FastHooks {
  Optimizer2& o;
  double energyGradient(std::vector<glm::dvec2>& grad) {
    const double e = o.cache_.energyGradient(o.soup_, o.soup_.pos, grad, o.cancel_);
    o.slide_.projectAll(grad); // sliding vertices: the tangential part
    return e;
  }
  // With the gradient: the accepted trial's is the next iteration's, less
  // what the repair changes (energy_cache.h).
  double energy(const std::vector<glm::dvec2>& q) {
    return o.cache_.energyGradient(o.soup_, q, o.trialGrad_, o.cancel_);
  }
  bool positive(const std::vector<glm::dvec2>& q) { return MeshEnergy2::allPositive(o.soup_, q, o.cancel_); }
  // The never-worse rule: every angle at or above the input's smallest (the
  // flips after a step cannot lower it: quality_floor.h).
  void belowFloor(const std::vector<glm::dvec2>& q, std::vector<std::uint32_t>& out) {
    if (o.options_.keepWorst)
      o.floor_.violators(o.soup_, q, out);
    o.chordsTooFar(q, out); // a curved boundary: its approximation too
  }
  // The line search's screen: positive, then belowFloor's list, the
  // positivity and the floor in one pass over the triangles.
  bool screen(const std::vector<glm::dvec2>& q, std::vector<std::uint32_t>& out) {
    if (o.options_.keepWorst) {
      if (!o.floor_.positiveWithViolators(o.soup_, q, out, o.cancel_))
        return false;
    } else if (!positive(q)) {
      return false;
    }
    o.chordsTooFar(q, out);
    return true;
  }
  bool recheckAround(const std::vector<glm::dvec2>& q, std::span<const std::uint32_t> vertices,
                     std::vector<std::uint32_t>& out) {
    elementsAround<3>(o.soup_, vertices, o.around_);
    if (!MeshEnergy2::positiveAmong(o.soup_, q, o.around_))
      return false;
    if (o.options_.keepWorst)
      o.floor_.violatorsAmong(o.soup_, q, o.around_, out);
    o.chordsTooFar(q, out);
    return true;
  }
  void scales(std::vector<double>& h, std::vector<double>& reach) { o.localScales(h, reach); }
  void heldAtStart(std::vector<char>& held) { held.clear(); } // (the floor holds in the line search alone)
  // A vertex sliding on a curved part moved along its tangent: back onto
  // the curve (boundary_curve2.h) before the trial is tested.
  void constrain(std::vector<glm::dvec2>& q, const std::vector<glm::dvec2>& p) {
    for (std::uint32_t v : o.curved_)
      if (q[v] != p[v])
        q[v] = o.curve_.lift(v, q[v]);
  }
  std::vector<glm::dvec2>& positions() { return o.soup_.pos; }
  // Lawson flips in 2D never lower the smallest angle: the floor needs no
  // second look here, and no vertex goes back to `before`.
  bool repair(IterationRecord2& rec, const std::vector<glm::dvec2>& /*before*/) {
    o.settleCurved();
    o.writeBack();
    // The scan on the soup's arrays (it matches the mesh), the flips on the
    // mesh, and only the triangles around the flips read back.
    const std::vector<Mesh2::EdgeHandle> illegal = illegalEdges(o.soup_, o.mesh_, o.cancel_);
    if (o.cancelRequested())
      return false;
    Repair2Stats flips = lawsonRepair2(o.mesh_, illegal);
    if (flips.flips > 0)
      o.soup_.updateAfterFlips(o.mesh_, flips.flippedEdges);
    rec.flips = flips.flips;
    rec.flippedEdges = std::move(flips.flippedEdges);
    return flips.flips > 0;
  }
  bool cancelled() const { return o.cancelRequested(); }
};

Optimizer2::FastHooks Optimizer2::fastHooks() {
  return FastHooks{*this};
}

void Optimizer2::moveVertexThesis(std::uint32_t vi, IterationRecord2& rec, Step* step) {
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
    step->vertex = vi;
    step->from = step->to = old;
  }
  if (!(len > 0.0))
    return;
  const glm::dvec2 moved = old + (thesisStep_ / len) * g;
  rec.secondsMove += since(tick);
  Step scratch;
  if (!moveVertexTo(vi, moved, rec, step ? *step : scratch)) {
    ++rec.rejectedMoves;
    return;
  }
  rec.maxDisplacement = std::max(rec.maxDisplacement, thesisStep_);
}

bool Optimizer2::moveVertexTo(std::uint32_t vi, const glm::dvec2& moved, IterationRecord2& rec, Step& step) {
  const Mesh2::VertexHandle v(static_cast<int>(vi));
  auto tick = Clock::now();
  step.vertex = vi;
  step.from = step.to = pos2(mesh_, v);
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
  if (!ok)
    return false;
  mesh_.set_point(v, {moved.x, moved.y, 0.0});

  tick = Clock::now();
  std::vector<Mesh2::EdgeHandle> seeds;
  for (auto fh : mesh_.vf_range(v))
    for (auto e : mesh_.fe_range(fh))
      seeds.push_back(e);
  Repair2Stats flips = lawsonRepair2(mesh_, seeds);
  rec.flips += flips.flips;
  rec.flippedEdges.insert(rec.flippedEdges.end(), flips.flippedEdges.begin(), flips.flippedEdges.end());
  rec.secondsRepair += since(tick);
  step.to = moved;
  step.moved = true;
  step.repair.flips = flips.flips;
  step.repair.flippedEdges = std::move(flips.flippedEdges);
  return true;
}

bool Optimizer2::isInterior(std::uint32_t v) const {
  return v < soup_.numVertices() && !soup_.fixed[v];
}

glm::dvec2 Optimizer2::vertexPosition(std::uint32_t v) const {
  return pos2(mesh_, Mesh2::VertexHandle(static_cast<int>(v)));
}

void Optimizer2::relaxationTargets(Relaxation relaxation, std::vector<glm::dvec2>& target) const {
  target.resize(interior_.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, interior_.size(), 1024), [&](const auto& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i)
      target[i] = relaxationTarget2(relaxation, soup_, soup_.pos, interior_[i]);
  });
}

double Optimizer2::sweepEnergy() {
  soup_ = TriangleSoup::fromMesh(mesh_);
  return MeshEnergy2::energy(soup_, soup_.pos, ws_);
}

template class OptimizerBase<Optimizer2, Mesh2, glm::dvec2, Optimizer2Options, IterationRecord2>;

} // namespace vdt
