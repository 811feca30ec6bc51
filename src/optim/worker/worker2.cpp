#include "optim/worker/worker2.h"

#include "core/base/errors.h"
#include "core/tri/mesh2.h"
#include "core/tri/quality2.h"
#include "optim/worker/snapshot_builder2.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>

namespace vdt {
namespace {

// The smallest interior angle of the mesh, in degrees (0 without triangles).
double minAngleDeg(const Mesh2& mesh) {
  double least = 180.0;
  for (auto f : mesh.faces()) {
    std::array<glm::dvec2, 3> p;
    std::size_t i = 0;
    for (auto v : mesh.fv_range(f))
      if (i < 3)
        p[i++] = pos2(mesh, v);
    for (const double a : angles2(p[0], p[1], p[2]))
      least = std::min(least, a);
  }
  return mesh.n_faces() > 0 ? least * (180.0 / std::numbers::pi) : 0.0;
}

void checkMesh(const Mesh2& mesh) {
  if (mesh.n_faces() == 0)
    throw InputError("the mesh has no triangles");
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
      throw InputError("vertex " + std::to_string(v.idx()) + " has a coordinate that is not a finite number");
  }
}

void checkOptions(const Optimizer2Options& o) {
  if (!std::isfinite(o.step))
    throw InputError("optimiser step must be a finite number, got " + std::to_string(o.step));
  if (!std::isfinite(o.tol) || o.tol < 0.0)
    throw InputError("optimiser tolerance must be a finite number >= 0, got " + std::to_string(o.tol));
  if (o.threads < 0)
    throw InputError("optimiser threads must be >= 0, got " + std::to_string(o.threads));
}

bool sameOptions(const Optimizer2Options& a, const Optimizer2Options& b) {
  return a.scheme == b.scheme && a.step == b.step && a.tol == b.tol && a.threads == b.threads;
}

} // namespace

OptimizationWorker2::OptimizationWorker2(Optimizer2Options options)
    : requestedOptions_(options), options_(options), builtOptions_(options) {
  checkOptions(options);
  thread_ = std::thread([this] { run(); });
}

OptimizationWorker2::OptimizationWorker2(std::unique_ptr<Mesh2> mesh, Optimizer2Options options)
    : OptimizationWorker2(options) {
  load(std::move(mesh)); // if it throws, the delegated-to constructor is done, so ~OptimizationWorker2 joins
}

OptimizationWorker2::OptimizationWorker2(const Mesh2& mesh, Optimizer2Options options)
    : OptimizationWorker2(std::make_unique<Mesh2>(mesh), options) {}

OptimizationWorker2::~OptimizationWorker2() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    cancel_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

void OptimizationWorker2::play() {
  {
    std::lock_guard lock(mutex_);
    playing_ = true;
    stepsLeft_ = 0;
    vertexStepsLeft_ = 0;
  }
  wake_.notify_one();
}

void OptimizationWorker2::pause() {
  std::lock_guard lock(mutex_);
  playing_ = false;
  stepsLeft_ = 0;
  vertexStepsLeft_ = 0;
}

void OptimizationWorker2::step(int n) {
  if (n <= 0)
    return;
  {
    std::lock_guard lock(mutex_);
    playing_ = false;
    stepsLeft_ = addSteps(stepsLeft_, n);
  }
  wake_.notify_one();
}

void OptimizationWorker2::stepVertex() {
  {
    std::lock_guard lock(mutex_);
    playing_ = false;
    stepsLeft_ = 0;
    ++vertexStepsLeft_;
  }
  wake_.notify_one();
}

void OptimizationWorker2::reset() {
  SnapshotPtr2 released; // the old snapshot is freed outside the lock
  {
    std::lock_guard lock(mutex_);
    if (!hasScene_)
      return;
    ++generation_;
    playing_ = false;
    stepsLeft_ = 0;
    vertexStepsLeft_ = 0;
    error_.clear();
    cancel_ = true;
    // The spare exists once the worker has finished with the scene's last
    // reset or load; until then the worker publishes iteration 0 itself.
    const bool shown = spare_ != nullptr;
    if (shown) {
      restartStatusLocked();
      released = publishLocked(std::move(spare_), true, true);
    }
    queue_.push_back(ResetCommand{shown});
  }
  wake_.notify_one();
}

void OptimizationWorker2::load(std::unique_ptr<Mesh2> mesh) {
  if (!mesh)
    throw InputError("no mesh to load");
  checkMesh(*mesh);
  std::shared_ptr<Snapshot2> oldSpare;
  {
    std::lock_guard lock(mutex_);
    ++generation_;
    hasScene_ = true;
    playing_ = false;
    stepsLeft_ = 0;
    vertexStepsLeft_ = 0;
    error_.clear();
    oldSpare = std::move(spare_); // the previous scene's: reset() must not show it any more
    queue_.push_back(LoadCommand{std::move(mesh)});
    cancel_ = true;
  }
  wake_.notify_one();
}

void OptimizationWorker2::load(const Mesh2& mesh) {
  load(std::make_unique<Mesh2>(mesh));
}

void OptimizationWorker2::setOptions(const Optimizer2Options& options) {
  {
    std::lock_guard lock(mutex_);
    requestedOptions_ = options;
    queue_.push_back(OptionsCommand{options});
  }
  wake_.notify_one();
}

void OptimizationWorker2::setPublishInterval(std::chrono::duration<double> interval) {
  std::lock_guard lock(mutex_);
  publishInterval_ = std::max(Clock::duration{0}, std::chrono::duration_cast<Clock::duration>(interval));
}

SnapshotPtr2 OptimizationWorker2::latest() const {
  return published_.latest();
}

WorkerStatus2 OptimizationWorker2::status() const {
  std::lock_guard lock(mutex_);
  WorkerStatus2 s;
  s.hasScene = hasScene_;
  s.playing = playing_;
  s.stepsLeft = stepsLeft_;
  s.phase = phase_;
  s.idle = !playing_ && stepsLeft_ == 0 && vertexStepsLeft_ == 0 && queue_.empty() &&
           phase_ == WorkerPhase::Idle && !unpublished_;
  s.converged = converged_;
  s.iteration = iteration_;
  s.energy = energy_;
  s.initialEnergy = initialEnergy_;
  s.initialMinAngleDeg = initialMinAngleDeg_;
  s.error = error_;
  return s;
}

std::vector<IterationSummary2> OptimizationWorker2::history() const {
  std::lock_guard lock(mutex_);
  return history_;
}

Optimizer2Options OptimizationWorker2::options() const {
  std::lock_guard lock(mutex_);
  return requestedOptions_;
}

// ---- the worker thread ----

void OptimizationWorker2::run() {
  enum class Work { Commands, Iterate, StepVertex, Publish };
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] {
      return stop_ || !queue_.empty() || unpublished_ || playing_ || stepsLeft_ > 0 || vertexStepsLeft_ > 0;
    });
    if (stop_)
      return;
    Work work = Work::Commands;
    if (queue_.empty()) {
      const bool canIterate = optimizer_ && !broken_;
      if (!canIterate) {
        stepsLeft_ = 0;
        vertexStepsLeft_ = 0;
      }
      if (playing_ && (!canIterate || optimizer_->converged()))
        playing_ = false;
      if (vertexStepsLeft_ > 0)
        work = Work::StepVertex;
      else if (playing_ || stepsLeft_ > 0)
        work = Work::Iterate;
      else if (unpublished_)
        work = Work::Publish;
      else
        continue;
    }
    // Every cancel request so far came with a command taken here (or the
    // stop), so the state it abandons is about to be replaced.
    cancel_ = false;
    std::vector<Command> commands;
    commands.swap(queue_);
    const std::uint64_t generation = generation_;
    if (work == Work::Iterate && stepsLeft_ > 0)
      --stepsLeft_;
    if (work == Work::StepVertex)
      --vertexStepsLeft_;
    phase_ = work == Work::Commands                              ? WorkerPhase::Preparing
             : work == Work::Iterate || work == Work::StepVertex ? WorkerPhase::Iterating
                                                                 : WorkerPhase::Publishing;
    lock.unlock();
    try {
      switch (work) {
      case Work::Commands:
        applyCommands(std::move(commands), generation);
        break;
      case Work::Iterate:
        iterateOnce(generation);
        break;
      case Work::StepVertex:
        stepVertexOnce(generation);
        break;
      case Work::Publish:
        publishCurrent(generation);
        break;
      }
    } catch (const InputError& e) {
      // Refused before anything changed (a vertex step under the fast
      // scheme, say): report it, stop the run, keep the optimiser.
      std::lock_guard errorLock(mutex_);
      error_ = e.what();
      playing_ = false;
      stepsLeft_ = 0;
      vertexStepsLeft_ = 0;
    } catch (const std::exception& e) {
      fail(e.what());
    } catch (...) {
      fail("unknown error in the optimisation thread");
    }
    lock.lock();
    phase_ = WorkerPhase::Idle;
  }
}

void OptimizationWorker2::applyCommands(std::vector<Command> commands, std::uint64_t generation) {
  // Only the last scene matters, and one restart covers any number of
  // resets; options are applied first so the rebuilt optimiser uses them.
  std::unique_ptr<Mesh2> scene;
  bool restartWanted = false, shown = false;
  for (Command& c : commands) {
    if (auto* l = std::get_if<LoadCommand>(&c)) {
      scene = std::move(l->mesh);
      restartWanted = true;
      shown = false;
    } else if (auto* r = std::get_if<ResetCommand>(&c)) {
      restartWanted = true;
      shown = r->shown && !scene;
    } else if (auto* o = std::get_if<OptionsCommand>(&c)) {
      try {
        checkOptions(o->options);
        options_ = o->options;
      } catch (const InputError& e) {
        std::lock_guard lock(mutex_);
        error_ = e.what();
      }
    }
  }
  if (restartWanted) {
    restart(std::move(scene), shown, generation);
    return;
  }
  if (optimizer_ && !broken_ && !sameOptions(options_, builtOptions_)) {
    std::unique_ptr<Optimizer2> rebuilt = makeOptimizer(optimizer_->mesh());
    optimizer_ = std::move(rebuilt);
    std::lock_guard lock(mutex_);
    converged_ = false;
  }
}

void OptimizationWorker2::restart(std::unique_ptr<Mesh2> scene, bool shown, std::uint64_t generation) {
  auto superseded = [&] {
    if (stop_)
      return true;
    std::lock_guard lock(mutex_);
    return generation_ != generation;
  };
  if (scene) {
    // Free the old scene first: two large scenes need not be in memory together.
    optimizer_.reset();
    initialSnapshot_.reset();
    initialMesh_ = std::move(scene);
  }
  // A reset at iteration 0 (pressed twice, say) keeps the optimiser: a
  // rebuild of 10^5 vertices would hold up the next play for no change.
  const bool keep = !scene && pristine_ && optimizer_ && !broken_ && sameOptions(options_, builtOptions_);
  if (!keep) {
    // Unusable until rebuilt; a superseded restart leaves it so, and the
    // reset or load that superseded it rebuilds.
    optimizer_.reset();
    broken_ = true;
  }
  done_ = 0;
  movedSincePublish_ = flippedSincePublish_ = false;
  lastFlippedEdges_.clear();
  lastPublish_ = Clock::now();
  // Show iteration 0 before the slow rebuild whenever its snapshot is known.
  if (initialSnapshot_ && !shown)
    publishRestart(std::make_shared<Snapshot2>(*initialSnapshot_), generation);
  if (!keep) {
    if (superseded())
      return;
    optimizer_ = makeOptimizer(*initialMesh_);
    broken_ = false;
  }
  pristine_ = true;
  if (!initialSnapshot_) {
    if (superseded())
      return;
    auto first = std::make_shared<Snapshot2>(makeSnapshot2(*initialMesh_, 0, optimizer_->energy()));
    initialSnapshot_ = first;
    publishRestart(std::move(first), generation);
  }
  prepareSpare(generation);
}

void OptimizationWorker2::publishRestart(std::shared_ptr<Snapshot2> snapshot, std::uint64_t generation) {
  SnapshotPtr2 released;
  const double minAngle = minAngleDeg(*initialMesh_); // in double: the snapshot's are floats
  std::lock_guard lock(mutex_);
  initialEnergy_ = snapshot->energy;
  initialMinAngleDeg_ = minAngle;
  if (generation_ != generation)
    return;
  restartStatusLocked();
  released = publishLocked(std::move(snapshot), true, true);
}

void OptimizationWorker2::prepareSpare(std::uint64_t generation) {
  if (stop_ || !initialSnapshot_)
    return;
  auto spare = std::make_shared<Snapshot2>(*initialSnapshot_);
  std::lock_guard lock(mutex_);
  if (generation_ == generation && !spare_)
    spare_ = std::move(spare);
}

void OptimizationWorker2::iterateOnce(std::uint64_t generation) {
  pristine_ = false; // even a cancelled iteration leaves its mark (the L-BFGS memory)
  IterationRecord2 record = optimizer_->iterate();
  if (record.cancelled || stop_)
    return; // a reset, load or the stop is pending, and it discards this state
  ++done_;
  movedSincePublish_ = movedSincePublish_ || record.maxDisplacement > 0.0;
  flippedSincePublish_ = flippedSincePublish_ || record.flips > 0;
  lastFlippedEdges_ = std::move(record.flippedEdges);
  const bool converged = optimizer_->converged();
  const double minAngle = minAngleDeg(optimizer_->mesh());
  bool publishNow = false;
  {
    std::lock_guard lock(mutex_);
    if (generation_ != generation)
      return;
    history_.push_back(
        {done_, record.energy, record.maxDisplacement, record.flips, record.seconds, minAngle});
    iteration_ = done_;
    energy_ = record.energy;
    converged_ = converged;
    if (converged)
      playing_ = false;
    unpublished_ = true;
    const bool stopping = !playing_ && stepsLeft_ == 0;
    publishNow = stopping || Clock::now() - lastPublish_ >= publishInterval_;
    if (publishNow)
      phase_ = WorkerPhase::Publishing;
  }
  if (publishNow)
    publishCurrent(generation);
}

void OptimizationWorker2::stepVertexOnce(std::uint64_t generation) {
  if (optimizer_->options().scheme != Scheme::Thesis)
    throw InputError("Step vertex needs the thesis scheme: the fast scheme moves all vertices at once");
  pristine_ = false;
  VertexStep2 step = optimizer_->stepVertex();
  if (stop_)
    return;
  movedSincePublish_ = movedSincePublish_ || step.moved;
  flippedSincePublish_ = flippedSincePublish_ || !step.flippedEdges.empty();
  lastFlippedEdges_ = step.flippedEdges;
  lastVertexStep_ = {step.vertex, step.from, step.to};
  {
    std::lock_guard lock(mutex_);
    if (generation_ != generation)
      return;
    if (step.iterationDone) {
      ++done_;
      const IterationRecord2& r = step.iteration;
      history_.push_back(
          {done_, r.energy, r.maxDisplacement, r.flips, r.seconds, minAngleDeg(optimizer_->mesh())});
      iteration_ = done_;
      energy_ = r.energy;
      converged_ = optimizer_->converged();
    }
    unpublished_ = true;
    phase_ = WorkerPhase::Publishing;
  }
  publishCurrent(generation);
}

void OptimizationWorker2::publishCurrent(std::uint64_t generation) {
  if (stop_)
    return;
  auto snapshot = std::make_shared<Snapshot2>(
      makeSnapshot2(optimizer_->mesh(), done_, optimizer_->energy(), lastFlippedEdges_));
  snapshot->movedVertex = lastVertexStep_.vertex;
  snapshot->movedFrom = lastVertexStep_.from;
  snapshot->movedTo = lastVertexStep_.to;
  snapshot->verticesDone = static_cast<int>(optimizer_->verticesDoneThisIteration());
  snapshot->initial = initialSnapshot_;
  lastVertexStep_ = {};
  SnapshotPtr2 released;
  {
    std::lock_guard lock(mutex_);
    if (generation_ != generation)
      return;
    released = publishLocked(std::move(snapshot), movedSincePublish_, flippedSincePublish_);
    unpublished_ = false;
  }
  movedSincePublish_ = flippedSincePublish_ = false;
  lastPublish_ = Clock::now();
}

void OptimizationWorker2::fail(const std::string& message) {
  broken_ = true; // the optimiser may be mid-iteration: only a reset or load makes it usable again
  std::lock_guard lock(mutex_);
  error_ = message;
  playing_ = false;
  stepsLeft_ = 0;
  vertexStepsLeft_ = 0;
  unpublished_ = false;
}

std::unique_ptr<Optimizer2> OptimizationWorker2::makeOptimizer(const Mesh2& mesh) {
  auto optimizer = std::make_unique<Optimizer2>(mesh, options_);
  optimizer->setCancelFlag(&cancel_);
  builtOptions_ = options_;
  return optimizer;
}

void OptimizationWorker2::restartStatusLocked() {
  history_.clear();
  iteration_ = 0;
  energy_ = initialEnergy_;
  converged_ = false;
  unpublished_ = false;
}

SnapshotPtr2 OptimizationWorker2::publishLocked(std::shared_ptr<Snapshot2> snapshot, bool moved,
                                                bool flipped) {
  return published_.publish(std::move(snapshot), moved, flipped);
}

} // namespace vdt
