#pragma once
// The definitions of OptimizationWorker (optimization_worker.h), for the
// files that instantiate it (worker2.cpp, worker3.cpp).
#include "core/base/errors.h"
#include "optim/worker/optimization_worker.h"
#include "optim/worker/optimization_worker_timeline.h"

#include <algorithm>
#include <utility>

namespace vdt {

template <class Optimizer, class Snapshot>
OptimizationWorker<Optimizer, Snapshot>::OptimizationWorker(Options options)
    : requestedOptions_(options), options_(options), builtOptions_(options) {
  checkOptions(options);
  thread_ = std::thread([this] { run(); });
}

// In each of these, if load() throws, the delegated-to constructor is done,
// so the destructor joins the thread.
template <class Optimizer, class Snapshot>
OptimizationWorker<Optimizer, Snapshot>::OptimizationWorker(const Mesh& mesh, Options options)
    : OptimizationWorker(options) {
  load(mesh);
}

template <class Optimizer, class Snapshot>
OptimizationWorker<Optimizer, Snapshot>::OptimizationWorker(Mesh&& mesh, Options options)
    : OptimizationWorker(options) {
  load(std::move(mesh));
}

template <class Optimizer, class Snapshot>
OptimizationWorker<Optimizer, Snapshot>::OptimizationWorker(std::unique_ptr<Mesh> mesh, Options options)
    : OptimizationWorker(options) {
  load(std::move(mesh));
}

template <class Optimizer, class Snapshot> OptimizationWorker<Optimizer, Snapshot>::~OptimizationWorker() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    cancel_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

template <class Optimizer, class Snapshot> void OptimizationWorker<Optimizer, Snapshot>::play() {
  {
    std::lock_guard lock(mutex_);
    if (converged_ && !viewingPast_)
      return;
    playing_ = true;
    stepsLeft_ = 0;
    vertexStepsLeft_ = 0;
  }
  wake_.notify_one();
}

template <class Optimizer, class Snapshot> void OptimizationWorker<Optimizer, Snapshot>::pause() {
  std::lock_guard lock(mutex_);
  playing_ = false;
  stepsLeft_ = 0;
  vertexStepsLeft_ = 0;
}

template <class Optimizer, class Snapshot> void OptimizationWorker<Optimizer, Snapshot>::step(int n) {
  if (n <= 0)
    return;
  {
    std::lock_guard lock(mutex_);
    playing_ = false;
    stepsLeft_ = addSteps(stepsLeft_, n);
  }
  wake_.notify_one();
}

template <class Optimizer, class Snapshot>
void OptimizationWorker<Optimizer, Snapshot>::dragVertex(std::uint32_t v, const Vec& to) {
  {
    std::lock_guard lock(mutex_);
    playing_ = false;
    stepsLeft_ = 0;
    vertexStepsLeft_ = 0;
    drag_ = std::make_pair(v, to);
  }
  wake_.notify_one();
}

template <class Optimizer, class Snapshot> void OptimizationWorker<Optimizer, Snapshot>::stepVertex() {
  {
    std::lock_guard lock(mutex_);
    playing_ = false;
    stepsLeft_ = 0;
    vertexStepsLeft_ = addSteps(vertexStepsLeft_, 1);
  }
  wake_.notify_one();
}

template <class Optimizer, class Snapshot> void OptimizationWorker<Optimizer, Snapshot>::reset() {
  SnapshotPtr released; // the old snapshot is freed outside the lock
  {
    std::lock_guard lock(mutex_);
    if (!hasScene_)
      return;
    ++generation_;
    playing_ = false;
    stepsLeft_ = 0;
    vertexStepsLeft_ = 0;
    drag_.reset();
    error_.clear();
    cancel_ = true;
    pending_.reset = true;
    pending_.shown = spare_ != nullptr;
    if (spare_) {
      restartStatusLocked();
      released = publishLocked(std::move(spare_), true, true);
    }
  }
  wake_.notify_one();
}

template <class Optimizer, class Snapshot>
void OptimizationWorker<Optimizer, Snapshot>::load(const Mesh& mesh) {
  Optimizer::checkMesh(mesh); // before the copy
  load(std::make_unique<Mesh>(mesh));
}

template <class Optimizer, class Snapshot> void OptimizationWorker<Optimizer, Snapshot>::load(Mesh&& mesh) {
  Optimizer::checkMesh(mesh);
  load(std::make_unique<Mesh>(std::move(mesh)));
}

template <class Optimizer, class Snapshot>
void OptimizationWorker<Optimizer, Snapshot>::load(std::unique_ptr<Mesh> mesh) {
  load(std::shared_ptr<const Mesh>(std::move(mesh)));
}

template <class Optimizer, class Snapshot>
void OptimizationWorker<Optimizer, Snapshot>::load(std::shared_ptr<const Mesh> mesh) {
  if (!mesh)
    throw InputError("no mesh to load");
  Optimizer::checkMesh(*mesh);
  std::shared_ptr<const Mesh> old; // a scene the worker has not taken yet is freed outside the lock
  std::shared_ptr<Snapshot> oldSpare;
  {
    std::lock_guard lock(mutex_);
    ++generation_;
    hasScene_ = true;
    playing_ = false;
    stepsLeft_ = 0;
    vertexStepsLeft_ = 0;
    drag_.reset();
    error_.clear();
    old = std::exchange(pending_.scene, std::move(mesh));
    pending_.shown = false;
    oldSpare = std::move(spare_); // the previous scene's: reset() must not show it any more
    cancel_ = true;
  }
  wake_.notify_one();
}

template <class Optimizer, class Snapshot>
void OptimizationWorker<Optimizer, Snapshot>::setOptions(const Options& options) {
  {
    std::lock_guard lock(mutex_);
    requestedOptions_ = options;
    pending_.options = options;
  }
  wake_.notify_one();
}

template <class Optimizer, class Snapshot>
void OptimizationWorker<Optimizer, Snapshot>::setPublishInterval(std::chrono::duration<double> interval) {
  std::lock_guard lock(mutex_);
  publishInterval_ = std::max(Clock::duration{0}, std::chrono::duration_cast<Clock::duration>(interval));
}

template <class Optimizer, class Snapshot>
typename OptimizationWorker<Optimizer, Snapshot>::SnapshotPtr
OptimizationWorker<Optimizer, Snapshot>::latest() const {
  return published_.latest();
}

template <class Optimizer, class Snapshot>
WorkerStatus OptimizationWorker<Optimizer, Snapshot>::status() const {
  std::lock_guard lock(mutex_);
  WorkerStatus s;
  s.hasScene = hasScene_;
  s.playing = playing_;
  s.stepsLeft = stepsLeft_;
  s.phase = phase_;
  s.idle = !pending_.any() && phase_ == WorkerPhase::Idle && !unpublished_ &&
           !(ready_ && (playing_ || stepsLeft_ > 0 || vertexStepsLeft_ > 0 || drag_));
  s.converged = converged_;
  s.stopReason = stopReason_;
  s.iteration = iteration_;
  s.energy = energy_;
  s.initial = initial_;
  s.error = error_;
  s.viewingPast = viewingPast_;
  s.shownFrame = shownFrame_;
  s.timelineVersion = timelineVersion_;
  return s;
}

template <class Optimizer, class Snapshot>
std::vector<HistoryRow> OptimizationWorker<Optimizer, Snapshot>::history() const {
  std::lock_guard lock(mutex_);
  return history_;
}

template <class Optimizer, class Snapshot>
typename OptimizationWorker<Optimizer, Snapshot>::Options
OptimizationWorker<Optimizer, Snapshot>::options() const {
  std::lock_guard lock(mutex_);
  return requestedOptions_;
}

// ---- the worker thread ----

template <class Optimizer, class Snapshot> void OptimizationWorker<Optimizer, Snapshot>::run() {
  enum class Work { Commands, Iterate, StepVertex, DragVertex, Publish };
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] {
      return stop_ || pending_.any() || unpublished_ ||
             (ready_ && (playing_ || stepsLeft_ > 0 || vertexStepsLeft_ > 0 || drag_));
    });
    if (stop_)
      return;
    const std::uint64_t generation = generation_;
    Work work = Work::Publish;
    Pending taken;
    std::pair<std::uint32_t, Vec> dragged{};
    if (pending_.any()) {
      work = Work::Commands;
      taken = std::exchange(pending_, Pending{});
      // Every cancel request so far came with a command taken here (or the
      // stop), so the state it abandons is about to be replaced.
      cancel_ = false;
      phase_ = WorkerPhase::Preparing;
    } else if (ready_ && drag_) {
      work = Work::DragVertex;
      dragged = *std::exchange(drag_, std::nullopt);
      phase_ = WorkerPhase::Iterating;
    } else if (ready_ && vertexStepsLeft_ > 0) {
      work = Work::StepVertex;
      --vertexStepsLeft_;
      phase_ = WorkerPhase::Iterating;
    } else if (ready_ && (playing_ || stepsLeft_ > 0)) {
      work = Work::Iterate;
      if (stepsLeft_ > 0)
        --stepsLeft_;
      phase_ = WorkerPhase::Iterating;
    } else {
      phase_ = WorkerPhase::Publishing;
    }
    lock.unlock();
    try {
      switch (work) {
      case Work::Commands:
        apply(std::move(taken), generation);
        break;
      case Work::Iterate:
        iterateOnce(generation);
        break;
      case Work::StepVertex:
        stepVertexOnce(generation);
        break;
      case Work::DragVertex:
        dragVertexOnce(dragged.first, dragged.second, generation);
        break;
      case Work::Publish:
        publishCurrent(generation);
        break;
      }
    } catch (const std::exception& e) {
      fail(e.what());
    } catch (...) {
      fail("unknown error in the optimisation thread");
    }
    lock.lock();
    phase_ = WorkerPhase::Idle;
  }
}

template <class Optimizer, class Snapshot>
bool OptimizationWorker<Optimizer, Snapshot>::superseded(std::uint64_t generation) const {
  if (stop_)
    return true;
  std::lock_guard lock(mutex_);
  return generation_ != generation;
}

template <class Optimizer, class Snapshot>
void OptimizationWorker<Optimizer, Snapshot>::apply(Pending pending, std::uint64_t generation) {
  // Options first, so that a rebuilt optimiser uses them.
  if (pending.options) {
    try {
      checkOptions(*pending.options);
      options_ = *pending.options;
    } catch (const InputError& e) {
      std::lock_guard lock(mutex_);
      error_ = e.what();
    }
  }
  if (pending.budget) {
    timeline_.setBudget(*pending.budget, viewed_);
    std::lock_guard lock(mutex_);
    timelineChangedLocked();
  }
  if (pending.scene || pending.reset) {
    const bool shown = pending.shown && !pending.scene;
    restart(std::move(pending.scene), shown, generation);
    return;
  }
  if (optimizer_ && !(options_ == builtOptions_)) {
    optimizer_ = makeOptimizer(optimizer_->mesh());
    std::lock_guard lock(mutex_);
    converged_ = false;
    stopReason_ = "";
  }
  if (pending.show && optimizer_)
    showFrameOnce(*pending.show, generation);
  if (pending.resume && viewed_ && optimizer_)
    branch(generation);
}

template <class Optimizer, class Snapshot>
void OptimizationWorker<Optimizer, Snapshot>::restart(std::shared_ptr<const Mesh> scene, bool shown,
                                                      std::uint64_t generation) {
  const bool newScene = scene != nullptr;
  if (newScene) {
    // Free the old scene first: two large scenes need not be in memory together.
    optimizer_.reset();
    initialSnapshot_.reset();
    initialMesh_ = std::move(scene);
  }
  if (!initialMesh_)
    return;
  // A reset at iteration 0 (pressed twice, say) keeps the optimiser: a
  // rebuild of 10^5 vertices would hold up the next play for no change.
  const bool keep = !newScene && pristine_ && optimizer_ && options_ == builtOptions_;
  if (!keep) {
    // Unusable until rebuilt; a superseded restart leaves it so, and the
    // reset or load that superseded it rebuilds.
    optimizer_.reset();
    std::lock_guard lock(mutex_);
    if (generation_ == generation)
      ready_ = false;
  }
  done_ = 0;
  lastRecord_ = {};
  lastPublish_ = Clock::now();
  timeline_.clear();
  viewed_.reset();
  // Show iteration 0 before the slow rebuild whenever its snapshot is known.
  if (initialSnapshot_ && !shown)
    publishInitial(generation);
  if (!keep) {
    if (superseded(generation))
      return;
    optimizer_ = makeOptimizer(*initialMesh_);
  }
  pristine_ = true;
  if (!initialSnapshot_) {
    if (superseded(generation))
      return;
    auto first = std::make_shared<Snapshot>(Snapshot::of(optimizer_->mesh(), 0, optimizer_->energy()));
    Record zero;
    zero.energy = optimizer_->energy();
    initialRow_ = Snapshot::historyRow(zero, optimizer_->mesh(), first.get());
    initialSnapshot_ = std::move(first);
    publishInitial(generation);
  }
  lastPublished_ = initialSnapshot_; // what reset() or publishInitial showed
  // The copy reset() will publish, made here so that reset() copies nothing
  // (a 2D snapshot holds its arrays by value).
  auto spare = std::make_shared<Snapshot>(*initialSnapshot_);
  recordFrame(Record{}, nullptr, false); // iteration 0
  std::lock_guard lock(mutex_);
  if (generation_ != generation)
    return;
  if (!spare_)
    spare_ = std::move(spare);
  ready_ = true;
}

template <class Optimizer, class Snapshot>
void OptimizationWorker<Optimizer, Snapshot>::publishInitial(std::uint64_t generation) {
  auto copy = std::make_shared<Snapshot>(*initialSnapshot_);
  SnapshotPtr released;
  std::lock_guard lock(mutex_);
  if (generation_ != generation)
    return;
  initial_ = initialRow_;
  restartStatusLocked();
  released = publishLocked(std::move(copy), true, true);
}

template <class Optimizer, class Snapshot>
void OptimizationWorker<Optimizer, Snapshot>::iterateOnce(std::uint64_t generation) {
  if (viewed_)
    branch(generation);
  pristine_ = false; // even a cancelled iteration leaves its mark (the L-BFGS memory)
  const Record record = optimizer_->iterate();
  if (record.cancelled || superseded(generation))
    return; // a reset, load or the stop is pending, and it discards this state
  ++done_;
  lastRecord_ = record;
  recordFrame(record, nullptr, false);
  const bool converged = optimizer_->converged();
  const char* stopReason = converged ? stopReasonText(optimizer_->stopReason()) : "";
  bool publishNow = false;
  {
    std::lock_guard lock(mutex_);
    if (generation_ != generation)
      return;
    const bool stopping = (!playing_ || converged) && stepsLeft_ == 0;
    publishNow = stopping || Clock::now() - lastPublish_ >= publishInterval_;
    if (publishNow)
      phase_ = WorkerPhase::Publishing;
  }
  // At 10^5 vertices the snapshot takes longer than a reset may wait (half
  // a second in 3D): it stops when the flag is raised, and is dropped.
  std::shared_ptr<Snapshot> snapshot;
  if (publishNow) {
    snapshot = build(record, nullptr);
    if (!snapshot)
      return;
  }
  const HistoryRow row = Snapshot::historyRow(record, optimizer_->mesh(), snapshot.get());
  SnapshotPtr released;
  {
    std::lock_guard lock(mutex_);
    if (generation_ != generation)
      return;
    history_.push_back(row);
    iteration_ = done_;
    energy_ = record.energy;
    converged_ = converged;
    stopReason_ = stopReason;
    if (converged)
      playing_ = false;
    unpublished_ = !snapshot;
    if (!snapshot)
      return;
  }
  publish(std::move(snapshot), generation);
}

template <class Optimizer, class Snapshot>
void OptimizationWorker<Optimizer, Snapshot>::stepVertexOnce(std::uint64_t generation) {
  if (optimizer_->options().scheme != Scheme::Thesis) {
    // Refused before anything changed: reported, the optimiser stays.
    std::lock_guard lock(mutex_);
    error_ = "Step vertex needs the thesis scheme: the fast scheme moves all vertices at once";
    vertexStepsLeft_ = 0;
    return;
  }
  if (viewed_)
    branch(generation);
  pristine_ = false;
  const Step step = optimizer_->stepVertex();
  if (step.iteration.cancelled || superseded(generation))
    return;
  if (step.iterationDone) {
    ++done_;
    lastRecord_ = step.iteration;
  }
  recordFrame(step.repair, &step, false);
  {
    std::lock_guard lock(mutex_);
    phase_ = WorkerPhase::Publishing;
  }
  std::shared_ptr<Snapshot> snapshot = build(step.repair, &step);
  if (!snapshot)
    return;
  if (step.iterationDone) {
    const HistoryRow row = Snapshot::historyRow(step.iteration, optimizer_->mesh(), snapshot.get());
    const bool converged = optimizer_->converged();
    const char* stopReason = converged ? stopReasonText(optimizer_->stopReason()) : "";
    std::lock_guard lock(mutex_);
    if (generation_ != generation)
      return;
    history_.push_back(row);
    iteration_ = done_;
    energy_ = step.iteration.energy;
    converged_ = converged;
    stopReason_ = stopReason;
  }
  publish(std::move(snapshot), generation);
}

template <class Optimizer, class Snapshot>
void OptimizationWorker<Optimizer, Snapshot>::dragVertexOnce(std::uint32_t v, const Vec& to,
                                                             std::uint64_t generation) {
  if (viewed_)
    branch(generation);
  pristine_ = false;
  Step step = optimizer_->dragVertex(v, to);
  step.dragged = true;
  if (!step.moved || superseded(generation))
    return;
  recordFrame(step.repair, &step, true);
  {
    std::lock_guard lock(mutex_);
    phase_ = WorkerPhase::Publishing;
    energy_ = step.energy;
    converged_ = false;
    stopReason_ = "";
  }
  std::shared_ptr<Snapshot> snapshot = build(step.repair, &step);
  if (snapshot)
    publish(std::move(snapshot), generation);
}

template <class Optimizer, class Snapshot>
void OptimizationWorker<Optimizer, Snapshot>::publishCurrent(std::uint64_t generation) {
  std::shared_ptr<Snapshot> snapshot = optimizer_ && !stop_ ? build(lastRecord_, nullptr) : nullptr;
  if (!snapshot) {
    std::lock_guard lock(mutex_);
    unpublished_ = false;
    return;
  }
  publish(std::move(snapshot), generation);
}

template <class Optimizer, class Snapshot>
std::shared_ptr<Snapshot> OptimizationWorker<Optimizer, Snapshot>::build(const Record& shown,
                                                                         const Step* step) {
  return build(optimizer_->mesh(), done_, optimizer_->energy(), shown, step, lastRecord_,
               optimizer_->verticesDoneThisIteration());
}

template <class Optimizer, class Snapshot>
std::shared_ptr<Snapshot> OptimizationWorker<Optimizer, Snapshot>::build(const Mesh& mesh, int iteration,
                                                                         double energy, const Record& shown,
                                                                         const Step* step, const Record& last,
                                                                         std::size_t verticesDone) {
  auto s = std::make_shared<Snapshot>(Snapshot::of(mesh, iteration, energy, shown, &cancel_));
  if (cancel_)
    return nullptr;
  s->last = last;
  if (step && step->vertex != Step::kNone) {
    s->vertexStep = *step;
    s->vertexStep.iteration = {}; // the record is `last`
  }
  s->verticesDone = verticesDone;
  s->initial = initialSnapshot_;
  return s;
}

template <class Optimizer, class Snapshot>
void OptimizationWorker<Optimizer, Snapshot>::publish(std::shared_ptr<Snapshot> snapshot,
                                                      std::uint64_t generation) {
  // Compared outside the lock: a few milliseconds at 10^6 elements, which
  // status() and latest() need not wait for.
  const bool moved = !lastPublished_ || !lastPublished_->samePositions(*snapshot);
  const bool flipped = !lastPublished_ || !lastPublished_->sameConnectivity(*snapshot);
  const SnapshotPtr shown = snapshot;
  SnapshotPtr released;
  {
    std::lock_guard lock(mutex_);
    if (generation_ != generation)
      return;
    released = publishLocked(std::move(snapshot), moved, flipped);
    unpublished_ = false;
  }
  lastPublished_ = shown;
  lastPublish_ = Clock::now();
}

template <class Optimizer, class Snapshot>
typename OptimizationWorker<Optimizer, Snapshot>::SnapshotPtr
OptimizationWorker<Optimizer, Snapshot>::publishLocked(std::shared_ptr<Snapshot> snapshot, bool moved,
                                                       bool flipped) {
  return published_.publish(std::move(snapshot), moved, flipped);
}

template <class Optimizer, class Snapshot>
void OptimizationWorker<Optimizer, Snapshot>::fail(const std::string& message) {
  // The optimiser may be mid-iteration: only a reset or load makes it usable again.
  optimizer_.reset();
  pristine_ = false;
  std::lock_guard lock(mutex_);
  error_ = message;
  playing_ = false;
  stepsLeft_ = 0;
  vertexStepsLeft_ = 0;
  unpublished_ = false;
  ready_ = false;
}

template <class Optimizer, class Snapshot>
std::unique_ptr<Optimizer> OptimizationWorker<Optimizer, Snapshot>::makeOptimizer(const Mesh& mesh) {
  auto optimizer = std::make_unique<Optimizer>(mesh, options_);
  optimizer->setCancelFlag(&cancel_);
  builtOptions_ = options_;
  return optimizer;
}

template <class Optimizer, class Snapshot>
void OptimizationWorker<Optimizer, Snapshot>::restartStatusLocked() {
  history_.clear();
  viewingPast_ = false;
  iteration_ = 0;
  energy_ = initial_.energy;
  converged_ = false;
  stopReason_ = "";
  unpublished_ = false;
}

} // namespace vdt
