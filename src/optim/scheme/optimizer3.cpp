#include "optim/scheme/optimizer3.h"

#include "optim/scheme/optimizer_base_impl.h"

#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/tet/delaunay3.h"
#include "core/tet/tet_flips.h"
#include "optim/energy/corner_incidence.h"
#include "optim/energy/flip_energy3.h"
#include "optim/energy/parallel_blocks.h"
#include "optim/energy/tet_energy.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <string>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <utility>

namespace vdt {
namespace {

// The unit vector along d when d lies on a coordinate axis (exactly), so
// that projections onto it are exact; plain normalisation otherwise.
glm::dvec3 unitDirection(const glm::dvec3& d) {
  for (int axis = 0; axis < 3; ++axis)
    if (d[(axis + 1) % 3] == 0.0 && d[(axis + 2) % 3] == 0.0) {
      glm::dvec3 e(0.0);
      e[axis] = d[axis] > 0.0 ? 1.0 : -1.0;
      return e;
    }
  return glm::normalize(d);
}

// --boundary slide in 3D: a boundary vertex whose boundary faces lie in one
// plane slides within it; one whose faces lie in exactly two planes, on a
// crease between two flat facets, slides along the crease when its two
// neighbours on it are collinear with it on either side. Coplanarity and
// collinearity are exact (orient3d, and zero orientations in the three
// coordinate planes). On a domain, a vertex of a curved part (its faces in
// more than two planes) slides on the smooth surface of boundary_surface3.h
// when no edge at it is a feature (kFeatureDeg). Vertices on a region
// interface, at corners and on features stay.
// The tangent plane of unit normal n as an orthonormal pair.
SlideDirections<glm::dvec3> tangentPlane(const glm::dvec3& n) {
  const glm::dvec3 a = std::abs(n.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  SlideDirections<glm::dvec3> d;
  d.count = 2;
  d.basis[0] = glm::normalize(glm::cross(n, a));
  d.basis[1] = glm::cross(n, d.basis[0]);
  return d;
}

// A dihedral angle between two boundary faces below 180° minus this makes a
// feature edge (the 150°), whose vertices do not slide on a curve.
constexpr double kFeatureDeg = 30.0;

void findSliders3(const TetComplex& mesh, bool curvedToo, BoundarySlide<glm::dvec3>& slide,
                  BoundarySurface3& surface, std::vector<VertexId>& curved) {
  std::vector<TetId> star;
  struct Plane {
    std::array<VertexId, 3> face;
    std::vector<VertexId> vertices; // of its faces at v, v excluded
  };
  std::vector<Plane> planes;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
    if (!mesh.isFixed(v) || mesh.vertexTet(v) == kNoTet)
      continue;
    mesh.incidentTets(v, star);
    planes.clear();
    bool ok = true, boundary = false;
    for (TetId t : star) {
      if (!mesh.isGhost(t)) {
        for (int i = 0; i < 4; ++i) // the faces through v of an interface stay
          if (mesh.tetVertices(t)[i] != v && mesh.isFinite(mesh.tetNeighbors(t)[i]) && mesh.isInterface(t, i))
            ok = false;
        continue;
      }
      boundary = true;
      std::array<VertexId, 3> f{};
      int k = 0;
      for (VertexId w : mesh.tetVertices(t))
        if (w != kInfinite)
          f[std::size_t(k++)] = w;
      const auto& P = mesh.points();
      Plane* home = nullptr;
      for (Plane& pl : planes) {
        bool coplanar = true;
        for (VertexId w : f)
          coplanar = coplanar && predicates::orient3d(P[pl.face[0]], P[pl.face[1]], P[pl.face[2]], P[w]) == 0;
        if (coplanar) {
          home = &pl;
          break;
        }
      }
      if (!home) {
        planes.push_back({f, {}});
        home = &planes.back();
      }
      for (VertexId w : f)
        if (w != v)
          home->vertices.push_back(w);
    }
    if (!ok || !boundary)
      continue;
    if (planes.size() > 2) {
      // Curved, where no edge at v is a feature: on the smooth surface. On a
      // domain only: a point cloud's hull is its points' convex hull, which
      // a vertex lifted onto a patch could dent (the hull of random points
      // in a cube is nearly flat on each side, not a curved surface).
      if (curvedToo && mesh.isDomain() && surface.smoothAt(v, kFeatureDeg)) {
        surface.track(v);
        slide.add(v, tangentPlane(surface.normal(v)), mesh.vertexCount());
        curved.push_back(v);
      }
      continue;
    }
    const glm::dvec3 p = mesh.point(v);
    SlideDirections<glm::dvec3> d;
    if (planes.size() == 1) {
      const auto& f = planes[0].face;
      const glm::dvec3 n =
          glm::cross(mesh.point(f[1]) - mesh.point(f[0]), mesh.point(f[2]) - mesh.point(f[0]));
      d.count = 2;
      if ((n.x == 0.0) + (n.y == 0.0) + (n.z == 0.0) == 2) {
        // A facet on a coordinate plane: the other two axes, exactly.
        int k = 0;
        for (int axis = 0; axis < 3; ++axis)
          if (n[axis] == 0.0) {
            glm::dvec3 e(0.0);
            e[axis] = 1.0;
            d.basis[std::size_t(k++)] = e;
          }
      } else {
        const glm::dvec3 e1 = glm::normalize(mesh.point(f[1]) - mesh.point(f[0]));
        d.basis = {e1, glm::normalize(glm::cross(glm::normalize(n), e1))};
      }
    } else {
      // The crease: the neighbours in both planes.
      std::vector<VertexId> shared;
      for (VertexId w : planes[0].vertices)
        if (std::find(planes[1].vertices.begin(), planes[1].vertices.end(), w) != planes[1].vertices.end() &&
            std::find(shared.begin(), shared.end(), w) == shared.end())
          shared.push_back(w);
      if (shared.size() != 2)
        continue;
      const glm::dvec3 a = mesh.point(shared[0]), b = mesh.point(shared[1]);
      // Exactly collinear: zero orientation in each coordinate plane.
      bool collinear = true;
      for (int axis = 0; axis < 3; ++axis) {
        const int i = (axis + 1) % 3, j = (axis + 2) % 3;
        collinear = collinear && predicates::orient2d({a[i], a[j]}, {p[i], p[j]}, {b[i], b[j]}) == 0;
      }
      if (!collinear || glm::dot(a - p, b - p) >= 0.0)
        continue;
      d.count = 1;
      d.basis[0] = unitDirection(b - a);
    }
    slide.add(v, d, mesh.vertexCount());
  }
}

} // namespace

Optimizer3::Optimizer3(TetComplex mesh, Optimizer3Options options) : OptimizerBase(std::move(mesh), options) {
  soup_ = TetSoup::fromComplex(mesh_);
  pos_ = mesh_.points();
  for (VertexId v = 0; v < mesh_.vertexCount(); ++v)
    if (!mesh_.isFixed(v) && mesh_.vertexTet(v) != kNoTet)
      interior_.push_back(v);
  if (options_.slideBoundary && options_.scheme == Scheme::Fast && options_.energy == Energy::Hyperbolic) {
    if (options_.slideCurved)
      surface_ = BoundarySurface3(mesh_);
    findSliders3(mesh_, options_.slideCurved, slide_, surface_, curved_);
    interior_.insert(interior_.end(), slide_.vertices().begin(), slide_.vertices().end());
    if (!curved_.empty()) {
      faceBound_.assign(mesh_.vertexCount(), 0.0);
      for (const auto& f : surface_.faces())
        for (VertexId v : f)
          if (surface_.tracked(v)) {
            curvedFaces_.push_back(f);
            curvedFaceSlider_.push_back(v);
            const double d = faceDeviation(curvedFaces_.size() - 1, pos_);
            for (VertexId w : f)
              faceBound_[w] = std::max(faceBound_[w], d);
            break;
          }
    }
  }
  arena_->execute([&] {
    energy_ = MeshEnergy3::energy(soup_, pos_, ws_);
    floor_ = QualityFloor3::of(soup_, pos_);
  });
}

double Optimizer3::faceDeviation(std::size_t k, const std::vector<glm::dvec3>& q) const {
  const auto& f = curvedFaces_[k];
  const glm::dvec3 centroid = (q[f[0]] + q[f[1]] + q[f[2]]) / 3.0;
  return glm::length(surface_.lift(curvedFaceSlider_[k], centroid) - centroid);
}

void Optimizer3::facesTooFar(const std::vector<glm::dvec3>& q, std::vector<std::uint32_t>& out) const {
  if (curvedFaces_.empty())
    return;
  // A lift walks the input's faces: in parallel, flags gathered in order.
  std::vector<char> far(curvedFaces_.size(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, curvedFaces_.size(), 256), [&](const auto& range) {
    for (std::size_t k = range.begin(); k != range.end(); ++k) {
      const auto& f = curvedFaces_[k];
      if (q[f[0]] == pos_[f[0]] && q[f[1]] == pos_[f[1]] && q[f[2]] == pos_[f[2]])
        continue; // the face as it was, within the bound
      const double bound = std::max({faceBound_[f[0]], faceBound_[f[1]], faceBound_[f[2]]});
      far[k] = faceDeviation(k, q) > bound ? 1 : 0;
    }
  });
  for (std::size_t k = 0; k < far.size(); ++k)
    if (far[k])
      out.insert(out.end(), curvedFaces_[k].begin(), curvedFaces_[k].end()); // (fixed ones hold anyway)
}

void Optimizer3::checkMesh(const TetComplex& mesh) {
  for (std::size_t v = 0; v < mesh.points().size(); ++v) {
    const glm::dvec3& p = mesh.points()[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InputError("vertex " + std::to_string(v) + " has a coordinate that is not a finite number");
  }
  if (mesh.finiteTetCount() == 0)
    throw InputError("the mesh has no tetrahedra");
}

Optimizer3::~Optimizer3() = default;

// How many interior vertices ahead localScales asks for their corners' values.
constexpr std::size_t kScalePrefetch = 4;

void Optimizer3::localScales(std::vector<double>& meanEdge, std::vector<double>& reach) const {
  // Per interior vertex (index into interior_), as FastAscent wants them.
  // First per tet, for each of its corners, the three edges at it and its
  // altitude (each tet's points read once, not once per corner: the reads
  // were a fifth of an iteration at 10^5 vertices); then per vertex, over
  // its corners in incidence order. The same expressions in the same order
  // as per corner, so the same values bit for bit; parallel and
  // deterministic.
  const std::size_t tets = soup_.tets.size();
  scaleScratch_.resize(4 * tets);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tets, 1024), [&](const auto& range) {
    for (std::size_t t = range.begin(); t != range.end(); ++t) {
      if (t + kCornerPrefetch < tets)
        prefetchCorners(soup_.tets[t + kCornerPrefetch], pos_.data());
      const auto& tet = soup_.tets[t];
      // The six edge lengths once (|q − p| and |p − q| are the same bits:
      // a difference's rounding is symmetric), summed per corner as before.
      std::array<std::array<double, 4>, 4> length{};
      for (std::uint32_t i = 0; i < 4; ++i)
        for (std::uint32_t j = i + 1; j < 4; ++j)
          length[i][j] = length[j][i] = glm::length(pos_[tet[j]] - pos_[tet[i]]);
      for (std::uint32_t k = 0; k < 4; ++k) {
        const glm::dvec3& a = pos_[tet[k]];
        const glm::dvec3& b = pos_[tet[(k + 1) % 4]];
        const glm::dvec3& c = pos_[tet[(k + 2) % 4]];
        const glm::dvec3& d = pos_[tet[(k + 3) % 4]];
        const double edges = length[k][(k + 1) % 4] + length[k][(k + 2) % 4] + length[k][(k + 3) % 4];
        const double sixV = std::abs(glm::dot(b - a, glm::cross(c - a, d - a)));
        const double twiceArea = glm::length(glm::cross(c - b, d - b));
        scaleScratch_[4 * t + k] = {edges, twiceArea > 0.0 ? sixV / twiceArea
                                                           : std::numeric_limits<double>::infinity()};
      }
    }
  });
  meanEdge.assign(interior_.size(), 0.0);
  reach.assign(interior_.size(), 0.0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, interior_.size(), 1024), [&](const auto& range) {
    for (std::size_t j = range.begin(); j != range.end(); ++j) {
      if (j + kScalePrefetch < interior_.size()) { // its corners' values lie anywhere in the scratch
        const VertexId ahead = interior_[j + kScalePrefetch];
        for (std::uint32_t i = soup_.incStart[ahead]; i < soup_.incStart[ahead + 1]; ++i)
          __builtin_prefetch(&scaleScratch_[soup_.incCorner[i]]);
      }
      const VertexId v = interior_[j];
      double sum = 0.0, minAltitude = std::numeric_limits<double>::infinity();
      const std::uint32_t n = soup_.incStart[v + 1] - soup_.incStart[v];
      for (std::uint32_t i = soup_.incStart[v]; i < soup_.incStart[v + 1]; ++i) {
        const auto& corner = scaleScratch_[soup_.incCorner[i]];
        sum += corner[0];
        minAltitude = std::min(minAltitude, corner[1]);
      }
      meanEdge[j] = n > 0 ? sum / (3.0 * n) : 0.0;
      reach[j] = std::isfinite(minAltitude) ? kReachOfAltitude * minAltitude : 0.0;
    }
  });
}

void Optimizer3::rebuild() {
  // Vertex ids survive: the points are distinct (no tet is flat), so the
  // v-th distinct point is vertex v. The fixed set is the caller's, kept.
  mesh_.adoptTets(delaunay3(mesh_.points()).mesh);
}

void Optimizer3::repair(const std::vector<TetId>& seeds, IterationRecord3& rec, const FlipGuard& guard) {
  // A rebuild is the Delaunay tetrahedralisation of the points, which
  // knows nothing of a domain's boundary: never for a domain.
  const bool mayRebuild = !mesh_.isDomain();
  flipMarks_.clear();
  createdSlots_.clear();
  rebuiltLast_ = false;
  if (options_.alwaysRebuild && mayRebuild) {
    ++counts_.rebuilds;
    rebuild();
    rebuiltLast_ = true;
    return;
  }
  // Each flip's mark, with its energy gain measured before the next flip
  // changes its tets; past the cap only the counters go on.
  const auto mark = [this](const FaceFlip& flip, const std::vector<TetId>& created) {
    if (flipMarks_.size() < kFlipMarksKept3)
      flipMarks_.push_back(flipMark3(mesh_, flip, created));
    createdSlots_.insert(createdSlots_.end(), created.begin(), created.end());
  };
  const Repair3Stats r = lawsonRepair3(mesh_, seeds, cancel_, guard, mark);
  const std::size_t room = kFlipMarksKept3 - std::min(kFlipMarksKept3, rec.flipMarks.size());
  rec.flipMarks.insert(rec.flipMarks.end(), flipMarks_.begin(),
                       flipMarks_.begin() + std::ptrdiff_t(std::min(room, flipMarks_.size())));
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
    // Stuck. A constrained Delaunay tetrahedralisation need not exist
    // without Steiner points, so on a domain the faces left illegal are
    // counted and kept (the complex is valid: every flip kept its tets
    // positive); elsewhere the rebuild restores Delaunay.
    ++rec.stuckRepairs;
    rec.stuckFaces += r.stuckFaces;
    if (mayRebuild) {
      ++counts_.rebuilds;
      rebuild();
      rebuiltLast_ = true;
    }
  }
}

// The complex's side of fastIteration (fast_ascent.h).
struct Optimizer3::FastHooks {
  Optimizer3& o;
  double energyGradient(std::vector<glm::dvec3>& grad) {
    const double e = o.cache_.energyGradient(o.soup_, o.pos_, grad, o.cancel_);
    o.slide_.projectAll(grad); // sliding vertices: the part within their facet or crease
    return e;
  }
  // With the gradient: the accepted trial's is the next iteration's, less
  // what the repair changes (energy_cache.h).
  double energy(const std::vector<glm::dvec3>& q) {
    return o.cache_.energyGradient(o.soup_, q, o.trialGrad_, o.cancel_);
  }
  bool keepWorst() const { return o.options_.keepWorst; }
  bool positive(const std::vector<glm::dvec3>& q) { return MeshEnergy3::allPositive(o.soup_, q, o.cancel_); }
  // The never-worse rule for the moves: every dihedral angle within the
  // input's extremes (quality_floor.h). The flips after them are held to it
  // by repairKeepingFloor.
  void belowFloor(const std::vector<glm::dvec3>& q, std::vector<std::uint32_t>& out) {
    o.facesTooFar(q, out); // a curved boundary: its approximation, always
    if (!keepWorst())
      return;
    o.floor_.violators(o.soup_, q, out);
  }
  // The line search's screen: positive, then belowFloor's list, the
  // positivity and the floor in one pass over the tets.
  bool screen(const std::vector<glm::dvec3>& q, std::vector<std::uint32_t>& out) {
    if (!keepWorst()) {
      if (!positive(q))
        return false;
      o.facesTooFar(q, out);
      return true;
    }
    std::vector<std::uint32_t> violators;
    if (!o.floor_.positiveWithViolators(o.soup_, q, violators, o.cancel_))
      return false;
    o.facesTooFar(q, out);
    out.insert(out.end(), violators.begin(), violators.end());
    return true;
  }
  bool recheckAround(const std::vector<glm::dvec3>& q, std::span<const std::uint32_t> vertices,
                     std::vector<std::uint32_t>& out) {
    elementsAround<4>(o.soup_, vertices, o.around_);
    if (!MeshEnergy3::positiveAmong(o.soup_, q, o.around_))
      return false;
    o.facesTooFar(q, out);
    if (keepWorst())
      o.floor_.violatorsAmong(o.soup_, q, o.around_, out);
    return true;
  }
  void scales(std::vector<double>& h, std::vector<double>& reach) { o.localScales(h, reach); }
  // Curved sliders' trial positions back onto the smooth boundary surface.
  void constrain(std::vector<glm::dvec3>& q, const std::vector<glm::dvec3>& p) {
    for (VertexId v : o.curved_)
      if (q[v] != p[v])
        q[v] = o.surface_.lift(v, q[v]);
  }
  // Vertices whose recent steps the floor took back rest a few moves.
  void heldAtStart(std::vector<char>& held) {
    held.clear();
    if (!keepWorst() || o.floorHold_.empty())
      return;
    held.assign(o.interior_.size(), 0);
    for (std::size_t i = 0; i < o.interior_.size(); ++i)
      if (std::uint8_t& rest = o.floorHold_[o.interior_[i]]; rest > 0) {
        held[i] = 1;
        --rest;
      }
  }
  std::vector<glm::dvec3>& positions() { return o.pos_; }
  bool repair(IterationRecord3& rec, const std::vector<glm::dvec3>& before) {
    const bool changed = keepWorst() ? o.repairKeepingFloor(before, rec) : plainRepair(rec);
    o.settleCurved();
    return changed;
  }
  bool plainRepair(IterationRecord3& rec) {
    for (VertexId v : o.interior_)
      o.mesh_.setPoint(v, o.pos_[v]);
    o.repair({}, rec);
    if (o.cancelRequested())
      return false;
    const bool changed = o.repairChanged(0, 0, rec);
    if (changed)
      o.soup_.updateConnectivity(o.mesh_);
    return changed;
  }
  bool cancelled() const { return o.cancelRequested(); }
};

Optimizer3::FastHooks Optimizer3::fastHooks() {
  return FastHooks{*this};
}

void Optimizer3::moveVertexThesis(VertexId v, IterationRecord3& rec, Step* step) {
  // The thesis' scheme: each interior vertex in turn moves by ε along its
  // normalised energy gradient, then Lawson flips around it. A move that
  // would invert a tet is skipped (the thesis moved unconditionally), and
  // when the flips get stuck the complex is rebuilt, so the mesh is valid
  // and Delaunay after every vertex; stuckRepairs counts the thesis' failures.
  std::vector<TetId>& star = thesisStar_;
  if (step) {
    step->vertex = v;
    step->from = step->to = mesh_.point(v);
  }
  auto tick = Clock::now();
  mesh_.incidentTets(v, star);
  glm::dvec3 g(0.0);
  for (TetId t : star) {
    if (mesh_.isGhost(t))
      continue;
    const auto& tv = mesh_.tetVertices(t);
    const auto& P = mesh_.points();
    const TetEnergyGradient eg = tetEnergyGradient(P[tv[0]], P[tv[1]], P[tv[2]], P[tv[3]]);
    g += eg.grad[static_cast<std::size_t>(mesh_.indexOf(t, v))];
  }
  rec.secondsEnergy += since(tick);

  tick = Clock::now();
  const double len = glm::length(g);
  if (!(len > 0.0))
    return;
  const glm::dvec3 old = mesh_.point(v);
  const glm::dvec3 moved = old + (thesisStep_ / len) * g;
  rec.secondsMove += since(tick);
  Step scratch;
  if (!moveVertexTo(v, moved, rec, step ? *step : scratch)) {
    ++rec.rejectedMoves;
    ++counts_.rejectedMoves;
    return;
  }
  rec.maxDisplacement = std::max(rec.maxDisplacement, thesisStep_);
}

bool Optimizer3::moveVertexTo(VertexId v, const glm::dvec3& moved, IterationRecord3& rec, Step& step) {
  std::vector<TetId>& star = thesisStar_;
  auto tick = Clock::now();
  mesh_.incidentTets(v, star);
  step.vertex = v;
  step.from = step.to = mesh_.point(v);
  bool ok = true;
  for (TetId t : star) {
    if (mesh_.isGhost(t))
      continue; // an interior vertex has no ghost tet; kept for safety
    std::array<glm::dvec3, 4> q;
    for (int k = 0; k < 4; ++k) {
      const VertexId w = mesh_.tetVertices(t)[k];
      q[k] = w == v ? moved : mesh_.point(w);
    }
    if (predicates::orient3d(q[0], q[1], q[2], q[3]) <= 0) {
      ok = false;
      break;
    }
  }
  rec.secondsMove += since(tick);
  if (!ok)
    return false;
  mesh_.setPoint(v, moved);
  tick = Clock::now();
  const std::size_t flipsBefore = rec.flips, stuckBefore = rec.stuckRepairs;
  repair(star, rec);
  rec.secondsRepair += since(tick);
  step.to = moved;
  step.moved = true;
  step.repair.flips = rec.flips - flipsBefore;
  step.repair.stuckRepairs = rec.stuckRepairs - stuckBefore;
  step.repair.flipMarks = flipMarks_;
  return true;
}

bool Optimizer3::isInterior(std::uint32_t v) const {
  return v < mesh_.vertexCount() && !mesh_.isFixed(v) && mesh_.vertexTet(v) != kNoTet;
}

glm::dvec3 Optimizer3::vertexPosition(std::uint32_t v) const {
  return mesh_.point(v);
}

void Optimizer3::relaxationTargets(Relaxation relaxation, std::vector<glm::dvec3>& target) const {
  target.resize(interior_.size());
  // CVT clips the cells near the boundary. The vertices with a boundary
  // face are the complex's hull vertices (a domain's boundary faces are hull
  // faces too), flagged already: no pass over the soup's faces.
  std::vector<char> onBoundary;
  if (relaxation == Relaxation::Cvt) {
    onBoundary.resize(soup_.numVertices());
    for (VertexId v = 0; v < onBoundary.size(); ++v)
      onBoundary[v] = mesh_.isOnHull(v) ? 1 : 0;
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, interior_.size(), 1024), [&](const auto& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i)
      target[i] = relaxationTarget3(relaxation, soup_, pos_, interior_[i], onBoundary);
  });
}

bool Optimizer3::repairChanged(std::size_t flipsBefore, std::size_t stuckBefore,
                               const IterationRecord3& rec) const {
  // A rebuild (a stuck repair, or always) makes a new complex; never on a domain.
  return rec.flips != flipsBefore ||
         (!mesh_.isDomain() && (rec.stuckRepairs != stuckBefore || options_.alwaysRebuild));
}

void Optimizer3::settleCurved() {
  for (VertexId v : curved_) {
    surface_.settle(v, pos_[v]);
    slide_.setDirections(v, tangentPlane(surface_.normal(v)));
  }
}

double Optimizer3::sweepEnergy() {
  floorHold_.clear(); // of other positions (a drag, a restored state)
  soup_ = TetSoup::fromComplex(mesh_);
  pos_ = mesh_.points();
  return MeshEnergy3::energy(soup_, pos_, ws_);
}

template class OptimizerBase<Optimizer3, TetComplex, glm::dvec3, Optimizer3Options, IterationRecord3>;

} // namespace vdt
