#pragma once
// The loops of optimizer_base.h, for the optimisers' .cpp files: each
// includes this and instantiates OptimizerBase over itself once its own
// hooks are complete.
#include "optim/scheme/optimizer_base.h"

#include "optim/scheme/restarts.h"

#include <glm/geometric.hpp>

namespace vdt {

template <class Derived, class Mesh, class Vec, class Options, class Record>
Record OptimizerBase<Derived, Mesh, Vec, Options, Record>::iterate() {
  Record rec;
  arena_->execute([&] {
    rec = options_.energy != Energy::Hyperbolic ? iterateRelaxation()
          : options_.scheme == Scheme::Fast     ? iterateFast()
                                                : iterateThesis();
  });
  return rec;
}

template <class Derived, class Mesh, class Vec, class Options, class Record>
Record OptimizerBase<Derived, Mesh, Vec, Options, Record>::iterateRelaxation() {
  const auto start = Clock::now();
  Record rec;
  auto hooks = derived().fastHooks();
  std::vector<Vec>& pos = hooks.positions();
  std::vector<Vec> target;
  auto tick = Clock::now();
  derived().relaxationTargets(options_.energy == Energy::Odt ? Relaxation::Odt : Relaxation::Cvt, target);
  std::vector<double> h, reach;
  hooks.scales(h, reach);
  rec.secondsEnergy += since(tick);
  tick = Clock::now();
  // Each vertex as far towards its target as keeps its simplices positive.
  const std::vector<Vec> before = pos;
  derived().dampedMove(target);
  double largest = 0.0; // of the moves relative to the local edge length
  for (std::size_t i = 0; i < interior_.size(); ++i) {
    const double d = glm::length(pos[interior_[i]] - before[interior_[i]]);
    rec.maxDisplacement = std::max(rec.maxDisplacement, d);
    if (h[i] > 0.0)
      largest = std::max(largest, d / h[i]);
  }
  const bool accepted = rec.maxDisplacement > 0.0;
  rec.secondsMove += since(tick);
  tick = Clock::now();
  if (accepted)
    hooks.repair(rec, before);
  rec.secondsRepair += since(tick);
  if (cancelRequested()) {
    rec.cancelled = true;
    return rec;
  }
  const double e0 = energy_;
  energy_ = hooks.energy(pos);
  ++iteration_;
  rec.iteration = iteration_;
  rec.energy = energy_;
  rec.seconds = since(start);
  // A fixed-point iteration: stop when the vertices have settled (every
  // move below 1e-9 of its local edge length twice in a row), or when no
  // move keeps the simplices positive.
  const double rel = std::abs(energy_ - e0) / std::max(std::abs(e0), 1e-300);
  smallRelaxationMoves_ = largest < 1e-9 || rel < options_.tol ? smallRelaxationMoves_ + 1 : 0;
  if (!accepted)
    stopReason_ = StopReason::NoAscent;
  else if (smallRelaxationMoves_ >= 2)
    stopReason_ = StopReason::Tolerance;
  converged_ = stopReason_ != StopReason::None;
  return rec;
}

template <class Derived, class Mesh, class Vec, class Options, class Record>
typename OptimizerBase<Derived, Mesh, Vec, Options, Record>::Step
OptimizerBase<Derived, Mesh, Vec, Options, Record>::stepVertex() {
  if (options_.scheme != Scheme::Thesis)
    throw InputError(
        "stepping one vertex needs the thesis scheme; the fast scheme moves all vertices at once");
  Step step;
  arena_->execute([&] {
    const auto start = Clock::now();
    if (cursor_ == 0)
      sweepStart_ = energy_;
    const double before = energy_;
    if (cursor_ < interior_.size())
      derived().moveVertexThesis(interior_[cursor_++], pending_, &step);
    pending_.seconds += since(start);
    if (cursor_ >= interior_.size()) {
      step.iterationDone = true;
      step.iteration = finishSweep();
    } else if (step.moved) {
      // The whole energy again (O(n), a few ms at 10^5 elements): exact
      // where a local sum would miss the triangles the flips reached. Only
      // single steps pay it; a sweep run at once evaluates once at its end.
      energy_ = derived().sweepEnergy();
    }
    step.energy = energy_;
    step.energyChange = energy_ - before;
  });
  return step;
}

template <class Derived, class Mesh, class Vec, class Options, class Record>
typename OptimizerBase<Derived, Mesh, Vec, Options, Record>::Step
OptimizerBase<Derived, Mesh, Vec, Options, Record>::dragVertex(std::uint32_t v, const Vec& to) {
  Step step;
  arena_->execute([&] {
    if (!derived().isInterior(v))
      return;
    const double before = energy_;
    Record rec;
    // The whole way, else half of it, and so on: a drag past a neighbour
    // stops short of it rather than not at all.
    for (int k = 0; k < 20 && !step.moved; ++k) {
      const Vec from = derived().vertexPosition(v);
      derived().moveVertexTo(v, from + std::ldexp(1.0, -k) * (to - from), rec, step);
    }
    if (!step.moved)
      return;
    energy_ = derived().sweepEnergy();
    step.energy = energy_;
    step.energyChange = energy_ - before;
    ascent_.reset(); // the curvature history is of other positions
    converged_ = false;
    stopReason_ = StopReason::None;
  });
  if (!step.moved)
    step.energy = energy_;
  return step;
}

template <class Derived, class Mesh, class Vec, class Options, class Record>
Record OptimizerBase<Derived, Mesh, Vec, Options, Record>::iterateFast() {
  const auto start = Clock::now();
  auto hooks = derived().fastHooks();
  Record rec = fastIteration<Vec, Record>(ascent_, hooks, interior_, options_.step, options_.tol, converged_);
  if (rec.cancelled)
    return rec;
  ++iteration_;
  energy_ = rec.energy;
  rec.iteration = iteration_;
  rec.seconds = since(start);
  if (converged_) // an iteration that moved nothing found no ascent step
    stopReason_ = rec.maxDisplacement > 0.0 ? StopReason::Tolerance : StopReason::NoAscent;
  return rec;
}

template <class Derived, class Mesh, class Vec, class Options, class Record>
Record OptimizerBase<Derived, Mesh, Vec, Options, Record>::iterateThesis() {
  const auto start = Clock::now();
  if (cursor_ == 0)
    sweepStart_ = energy_;
  for (; cursor_ < interior_.size(); ++cursor_) {
    if (cancelRequested()) {
      Record rec = std::exchange(pending_, Record{});
      rec.cancelled = true;
      return rec;
    }
    derived().moveVertexThesis(interior_[cursor_], pending_, nullptr);
  }
  pending_.seconds += since(start);
  return finishSweep();
}

template <class Derived, class Mesh, class Vec, class Options, class Record>
Record OptimizerBase<Derived, Mesh, Vec, Options, Record>::finishSweep() {
  Record rec = std::exchange(pending_, Record{});
  cursor_ = 0;
  const auto tick = Clock::now();
  const double e0 = sweepStart_; // vertex steps may have updated energy_ on the way
  energy_ = derived().sweepEnergy();
  rec.secondsEnergy += since(tick);
  rec.seconds += since(tick);
  if (cancelRequested()) { // the energy is meaningless then
    rec.cancelled = true;
    return rec;
  }
  ++iteration_;
  rec.step = thesisStep_;
  const double rel = std::abs(energy_ - e0) / std::max(std::abs(e0), 1e-300);
  // The stopping rule of scheme.h: tolerance, stall, or the ε schedule's floor.
  if (energy_ > bestEnergy_) {
    bestEnergy_ = energy_;
    stalledSweeps_ = 0;
  } else {
    ++stalledSweeps_;
    if (options_.stepSchedule)
      thesisStep_ *= 0.5;
  }
  if (rel < options_.tol)
    stopReason_ = StopReason::Tolerance;
  else if (options_.stepSchedule && thesisStep_ < kThesisStepFloor * options_.step)
    stopReason_ = StopReason::StepFloor;
  else if (!options_.stepSchedule && stalledSweeps_ >= kThesisStallSweeps)
    stopReason_ = StopReason::Stalled;
  converged_ = stopReason_ != StopReason::None;
  rec.iteration = iteration_;
  rec.energy = energy_;
  return rec;
}

template <class Derived, class Mesh, class Vec, class Options, class Record>
void OptimizerBase<Derived, Mesh, Vec, Options, Record>::perturb(double fraction, std::uint64_t seed) {
  arena_->execute([&] {
    auto hooks = derived().fastHooks();
    std::vector<Vec>& pos = hooks.positions();
    std::vector<double> h, reach;
    hooks.scales(h, reach);
    RestartRandom random(seed);
    std::vector<Vec> target(interior_.size());
    for (std::size_t i = 0; i < interior_.size(); ++i)
      target[i] = pos[interior_[i]] + slide_.project(interior_[i], (fraction * h[i]) * random.inBall<Vec>());
    const std::vector<Vec> start = pos;
    derived().dampedMove(target);
    // A vertex taken back can make another element worse or flat (its other
    // vertices moved): take back the vertices of each violator until none is
    // new; if a simplex is then inverted, no perturbation at all.
    std::vector<char> back(pos.size(), 0);
    std::vector<std::uint32_t> bad;
    for (bool again = true; again;) {
      again = false;
      bad.clear();
      hooks.belowFloor(pos, bad);
      for (std::uint32_t v : bad)
        if (!back[v]) {
          back[v] = 1;
          pos[v] = start[v];
          again = true;
        }
    }
    if (!hooks.positive(pos))
      pos = start;
    Record rec;
    hooks.repair(rec, start);
  });
  adoptChangedMesh();
  // Each scheme's stopping rule starts again (thesis: its stall count and
  // ε; odt/cvt: the settled count).
  converged_ = false;
  stopReason_ = StopReason::None;
  bestEnergy_ = -1.0;
  stalledSweeps_ = 0;
  smallRelaxationMoves_ = 0;
  thesisStep_ = options_.step;
}

template <class Derived, class Mesh, class Vec, class Options, class Record>
void OptimizerBase<Derived, Mesh, Vec, Options, Record>::restoreMesh(const Mesh& mesh) {
  mesh_ = mesh;
  adoptChangedMesh();
}

template <class Derived, class Mesh, class Vec, class Options, class Record>
void OptimizerBase<Derived, Mesh, Vec, Options, Record>::adoptChangedMesh() {
  arena_->execute([&] { energy_ = derived().sweepEnergy(); });
  ascent_.reset();
}

template <class Derived, class Mesh, class Vec, class Options, class Record>
bool OptimizerBase<Derived, Mesh, Vec, Options, Record>::meetsFloor() {
  std::vector<std::uint32_t> bad;
  arena_->execute([&] {
    auto hooks = derived().fastHooks();
    hooks.belowFloor(hooks.positions(), bad);
  });
  return bad.empty();
}

} // namespace vdt
