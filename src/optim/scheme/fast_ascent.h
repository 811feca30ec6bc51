#pragma once
// The move of the "fast" scheme (SPEC §1.5), shared by the 2D and 3D
// optimisers: an L-BFGS ascent direction preconditioned by h² (h the local
// edge length, so h²·g has the units of a displacement), each vertex's
// displacement capped by its reach (a fraction of its smallest altitude, so
// one needle or sliver cannot shrink every vertex's step), and a backtracking
// Armijo line search that accepts a step only when no simplex inverts
// (exact test) and the energy rises enough. The caller supplies the mesh:
// the inversion test and the energy at trial positions.
#include "optim/scheme/lbfgs.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <span>
#include <vector>

namespace vdt {

// How far one vertex may move in one step, as a fraction of its smallest
// altitude (from the vertex, in its triangles or tets): if only it moved, no
// simplex could flatten; the exact inversion check covers neighbours moving
// towards each other (and, in 2D, the slack of obtuse angles).
inline constexpr double kReachOfAltitude = 0.3;

template <class Vec> struct AscentStep {
  bool accepted = false;
  bool cancelled = false;
  double energy = 0.0;          // at the accepted positions (e0 when none)
  double maxDisplacement = 0.0; // of the accepted step
  int trials = 0;               // line-search trials
  double energySeconds = 0.0;   // time spent in the energy callback
};

template <class Vec> class FastAscent {
public:
  static constexpr double kMaxRelativeMove = 0.5; // cap per vertex, in units of its local length h
  static constexpr double kArmijo = 1e-4;
  static constexpr int kMaxTrials = 40;

  // One move. interior: the movable vertices; g, h, reach: per interior
  // vertex (index i into interior) the energy gradient, the local length and
  // the displacement cap; pos: all positions now; trial: scratch of pos's
  // size, left holding the accepted positions when accepted. firstStep: the
  // plain gradient step's largest move, as a fraction of h. energy(trial)
  // and cancelled() are the caller's; screen(trial, out) is false when an
  // element is not strictly positive (exact test), else it lists in `out`
  // the vertices of elements the trial leaves worse than the never-worse
  // floor (quality_floor.h): those vertices are held where they are for
  // this move and the trial is made again at the same length, so one bad
  // element holds back its own vertices, not the whole mesh;
  // recheck(trial, vertices, out) is the same screen for the elements
  // around the vertices just held only.
  // heldAtStart (per interior index, or empty): vertices held from the
  // start, left out of the step's scaling too (the 3D repair took their
  // last steps back; without this, the step they are not allowed to take
  // would set the length of everyone else's).
  // constrain(trial, pos) puts the trial positions back on the constraints
  // a vertex moves on (a curved boundary, boundary_slide.h) before they are
  // tested.
  template <class Constrain, class Screen, class Recheck, class Energy, class Cancelled>
  AscentStep<Vec> move(double e0, std::span<const std::uint32_t> interior, const std::vector<Vec>& g,
                       const std::vector<double>& h, const std::vector<double>& reach,
                       const std::vector<Vec>& pos, std::vector<Vec>& trial, double firstStep,
                       std::span<const char> heldAtStart, Constrain&& constrain, Screen&& screen,
                       Recheck&& recheck, Energy&& energy, Cancelled&& cancelled) {
    using Clock = std::chrono::steady_clock;
    AscentStep<Vec> out;
    out.energy = e0;
    const std::size_t m = interior.size();
    std::vector<std::int64_t> slot(pos.size(), -1); // interior index of each vertex
    for (std::size_t i = 0; i < m; ++i)
      slot[interior[i]] = static_cast<std::int64_t>(i);
    std::vector<char> held(m, 0);
    if (heldAtStart.size() == m)
      std::copy(heldAtStart.begin(), heldAtStart.end(), held.begin());
    std::vector<std::uint32_t> bad, newlyHeld;
    // f = −E is minimised, as in the textbook L-BFGS.
    std::vector<Vec> gf(m);
    for (std::size_t i = 0; i < m; ++i)
      gf[i] = -g[i];
    if (haveLastStep_)
      memory_.push(lastStep_, lastGrad_, gf);
    std::vector<double> precond(m);
    for (std::size_t i = 0; i < m; ++i)
      precond[i] = h[i] * h[i];

    auto maxRelative = [&](const std::vector<Vec>& p) {
      double r = 0.0;
      for (std::size_t i = 0; i < m; ++i)
        if (!held[i])
          r = std::max(r, glm::length(p[i]) / h[i]);
      return r;
    };
    auto gradientDirection = [&] {
      std::vector<Vec> p(m);
      for (std::size_t i = 0; i < m; ++i)
        p[i] = held[i] ? Vec(0.0) : precond[i] * g[i];
      const double r = maxRelative(p);
      if (r > 0.0)
        for (auto& pi : p)
          pi *= firstStep / r;
      return p;
    };

    trial = pos;
    std::vector<Vec> step(m);
    for (int attempt = 0; attempt < 2 && !out.accepted; ++attempt) {
      std::vector<Vec> p = memory_.empty() ? gradientDirection() : memory_.direction(gf, precond);
      double slope = blockDot(p, g);
      if (!(slope > 0.0)) { // not an ascent direction: forget the curvature history
        memory_.clear();
        p = gradientDirection();
        slope = blockDot(p, g);
      }
      if (!(slope > 0.0))
        break; // zero gradient: nothing to do
      const double r = maxRelative(p);
      double alpha = r > kMaxRelativeMove ? kMaxRelativeMove / r : 1.0;
      for (int t = 0; t < kMaxTrials; ++t, alpha *= 0.5) {
        if (cancelled()) {
          out.cancelled = true;
          return out;
        }
        ++out.trials;
        double stepSlope = 0.0;
        for (std::size_t i = 0; i < m; ++i) {
          Vec si = held[i] ? Vec(0.0) : alpha * p[i];
          const double len = glm::length(si);
          if (len > reach[i])
            si *= reach[i] / len;
          step[i] = si;
          stepSlope += glm::dot(si, g[i]);
          trial[interior[i]] = pos[interior[i]] + si;
        }
        constrain(trial, pos);
        bad.clear();
        if (!screen(trial, bad))
          continue;
        // Again at this length without the vertices listed, until none is
        // new (m vertices at most). Only the elements around the newly held
        // vertices can change their verdict: any other keeps its positions,
        // and one below the floor had all its vertices held.
        bool positiveStill = true;
        for (;;) {
          newlyHeld.clear();
          for (std::uint32_t v : bad)
            if (slot[v] >= 0 && !held[static_cast<std::size_t>(slot[v])]) {
              held[static_cast<std::size_t>(slot[v])] = 1;
              newlyHeld.push_back(v);
            }
          if (newlyHeld.empty())
            break;
          if (cancelled()) {
            out.cancelled = true;
            return out;
          }
          ++out.trials;
          for (std::uint32_t v : newlyHeld) {
            const auto i = static_cast<std::size_t>(slot[v]);
            step[i] = Vec(0.0);
            trial[v] = pos[v] + step[i];
          }
          stepSlope = 0.0;
          for (std::size_t i = 0; i < m; ++i)
            stepSlope += glm::dot(step[i], g[i]);
          bad.clear();
          if (!recheck(trial, std::span<const std::uint32_t>(newlyHeld), bad)) {
            positiveStill = false;
            break;
          }
        }
        if (!positiveStill)
          continue;
        // Every vertex listed is held or fixed now: their elements are as
        // they were, at or above the floor.
        const auto te = Clock::now();
        const double e = energy(trial);
        out.energySeconds += std::chrono::duration<double>(Clock::now() - te).count();
        if (cancelled()) { // e is meaningless then
          out.cancelled = true;
          return out;
        }
        if (e >= e0 + kArmijo * stepSlope) {
          out.accepted = true;
          out.energy = e;
          break;
        }
      }
      if (!out.accepted)
        memory_.clear(); // retry once along the plain gradient
    }
    if (out.accepted) {
      for (const Vec& si : step)
        out.maxDisplacement = std::max(out.maxDisplacement, glm::length(si));
      lastStep_ = std::move(step);
      lastGrad_ = std::move(gf);
      haveLastStep_ = true;
    } else {
      haveLastStep_ = false;
    }
    return out;
  }

  // The repair after a move may take some vertices' steps back (3D, the
  // never-worse floor): the curvature pair must hold the step really taken.
  template <class Positions>
  void amendLastStep(std::span<const std::uint32_t> interior, const Positions& before,
                     const Positions& after) {
    if (!haveLastStep_)
      return;
    for (std::size_t i = 0; i < interior.size(); ++i)
      lastStep_[i] = after[interior[i]] - before[interior[i]];
  }

  // Forgets the curvature history and the convergence count: the positions
  // changed by other means (a vertex dragged by hand).
  void reset() {
    memory_.clear();
    haveLastStep_ = false;
    smallChanges_ = 0;
  }

  // Convergence after an iteration from e0 to e1: no ascent step, or two
  // relative changes below tol in a row (one can come from a short
  // line-search step).
  bool converged(double e0, double e1, bool accepted, double tol) {
    const double rel = std::abs(e1 - e0) / std::max(std::abs(e0), 1e-300);
    smallChanges_ = (!accepted || rel < tol) ? smallChanges_ + 1 : 0;
    return !accepted || smallChanges_ >= 2;
  }

private:
  LbfgsMemory<Vec> memory_;
  std::vector<Vec> lastStep_, lastGrad_;
  bool haveLastStep_ = false;
  int smallChanges_ = 0;
};

// One whole fast-scheme iteration over any mesh: E and ∇E, the move above,
// the accepted positions handed back with a Delaunay repair, and E again when
// the repair changed the connectivity. `Mesh` supplies
//   double energyGradient(std::vector<Vec>& grad)  E and ∇E (all vertices) now
//   double energy(const std::vector<Vec>& pos)     E at trial positions
//   bool screen(const std::vector<Vec>& pos, std::vector<std::uint32_t>& out)
//                                                  no simplex inverted (exact), and if so the
//                                                  vertices of elements below the never-worse
//                                                  floor (and off a curved boundary's bound)
//   bool recheckAround(const std::vector<Vec>& pos, std::span<const std::uint32_t> vertices,
//                      std::vector<std::uint32_t>& out)
//                                                  the same for the elements around `vertices`
//                                                  only (FastAscent::move's recheck)
//   void scales(std::vector<double>& h, std::vector<double>& reach)  per interior vertex
//   std::vector<Vec>& positions()                  all vertices' positions now
//   bool repair(Record& rec, const std::vector<Vec>& before)
//                                                  after positions() took the step from `before`:
//                                                  write it back, restore Delaunay, fill rec's flips;
//                                                  may take vertices back to `before` (3D floor);
//                                                  true when the connectivity or the positions
//                                                  changed (E must be evaluated again)
//   void heldAtStart(std::vector<char>& held)      per interior vertex: held for this move (or empty)
//   void constrain(std::vector<Vec>& trial, const std::vector<Vec>& pos)
//                                                  trial positions back onto curved boundaries
//   bool cancelled()
// and Record the timing fields (secondsEnergy, secondsMove, secondsRepair),
// lineSearchTrials, maxDisplacement, energy and cancelled. Returns with
// rec.cancelled set, and nothing else meaningful, when cancelled.
template <class Vec, class Record, class Mesh>
Record fastIteration(FastAscent<Vec>& ascent, Mesh& mesh, std::span<const std::uint32_t> interior,
                     double firstStep, double tol, bool& converged) {
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  Record rec;
  auto tick = Clock::now();
  std::vector<Vec> grad;
  const double e0 = mesh.energyGradient(grad);
  rec.secondsEnergy += since(tick);
  if (mesh.cancelled()) {
    rec.cancelled = true;
    return rec;
  }

  tick = Clock::now();
  std::vector<double> h, reach;
  mesh.scales(h, reach);
  std::vector<Vec> g(interior.size());
  for (std::size_t i = 0; i < interior.size(); ++i)
    g[i] = grad[interior[i]];
  std::vector<Vec> trial;
  std::vector<char> held;
  mesh.heldAtStart(held);
  const AscentStep<Vec> step = ascent.move(
      e0, interior, g, h, reach, mesh.positions(), trial, firstStep, held,
      [&](std::vector<Vec>& q, const std::vector<Vec>& p) { mesh.constrain(q, p); },
      [&](const std::vector<Vec>& q, std::vector<std::uint32_t>& out) { return mesh.screen(q, out); },
      [&](const std::vector<Vec>& q, std::span<const std::uint32_t> vertices,
          std::vector<std::uint32_t>& out) { return mesh.recheckAround(q, vertices, out); },
      [&](const std::vector<Vec>& q) { return mesh.energy(q); }, [&] { return mesh.cancelled(); });
  rec.lineSearchTrials = step.trials;
  rec.secondsMove = since(tick) - step.energySeconds;
  rec.secondsEnergy += step.energySeconds;
  if (step.cancelled) {
    rec.cancelled = true;
    return rec;
  }
  double e1 = step.energy;

  if (step.accepted) {
    rec.maxDisplacement = step.maxDisplacement;
    mesh.positions().swap(trial); // trial: the positions before the step
    tick = Clock::now();
    const bool changed = mesh.repair(rec, trial);
    ascent.amendLastStep(interior, trial, mesh.positions());
    rec.secondsRepair = since(tick);
    if (mesh.cancelled()) {
      rec.cancelled = true;
      return rec;
    }
    if (changed) {
      const auto te = Clock::now();
      e1 = mesh.energy(mesh.positions());
      rec.secondsEnergy += since(te);
      if (mesh.cancelled()) {
        rec.cancelled = true;
        return rec;
      }
    }
  }
  converged = ascent.converged(e0, e1, step.accepted, tol);
  rec.energy = e1;
  return rec;
}

} // namespace vdt
