#include "optim/worker/worker3.h"

#include "core/base/errors.h"
#include "core/tet/quality3.h"
#include "optim/energy/tet_energy.h" // kTetEnergyMax
#include "optim/report/evaluate3.h"

#include <cmath>
#include <utility>

namespace vdt {
namespace {

void checkMesh(const TetComplex& mesh) {
  for (std::size_t v = 0; v < mesh.points().size(); ++v) {
    const glm::dvec3& p = mesh.points()[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InputError("vertex " + std::to_string(v) + " has a coordinate that is not a finite number");
  }
  if (mesh.finiteTetCount() == 0)
    throw InputError("the mesh has no tetrahedra");
}

void checkOptions(const Optimizer3Options& o) {
  if (!std::isfinite(o.step))
    throw InputError("optimiser step must be a finite number, got " + std::to_string(o.step));
  if (!std::isfinite(o.tol) || o.tol < 0.0)
    throw InputError("optimiser tolerance must be a finite number >= 0, got " + std::to_string(o.tol));
  if (o.threads < 0)
    throw InputError("optimiser threads must be >= 0, got " + std::to_string(o.threads));
}

bool sameOptions(const Optimizer3Options& a, const Optimizer3Options& b) {
  return a.scheme == b.scheme && a.step == b.step && a.tol == b.tol && a.threads == b.threads &&
         a.alwaysRebuild == b.alwaysRebuild;
}

} // namespace

Snapshot3 makeSnapshot3(const TetComplex& complex, int iteration, double energy,
                        const std::atomic<bool>* cancel) {
  if (cancel && cancel->load(std::memory_order_relaxed))
    return {};
  auto mesh = std::make_shared<TetMesh>(complex.toTetMesh());
  // One pass gives the summary and the per-tet values to colour by, in the
  // order of mesh->tets (finite tets in slot order).
  TetResults3 perTet;
  Quality3 e = evaluate3(complex, &perTet, cancel);
  if (cancel && cancel->load(std::memory_order_relaxed))
    return {};
  auto values = std::make_shared<TetValues3>();
  const std::size_t m = perTet.quality.size();
  values->minDihedralDeg.resize(m);
  values->radiusRatio.resize(m);
  values->energyRatio.resize(m);
  for (std::size_t t = 0; t < m; ++t) {
    values->minDihedralDeg[t] = perTet.quality[t].minDihedralDeg;
    values->radiusRatio[t] = perTet.quality[t].radiusRatio;
    values->energyRatio[t] = perTet.energy[t] / kTetEnergyMax;
  }

  Snapshot3 s;
  s.quality = std::move(e);
  for (VertexId v = 0; v < complex.vertexCount(); ++v) {
    if (complex.vertexTet(v) == kNoTet)
      continue;
    ++s.vertices;
    s.boundaryVertices += complex.isOnHull(v) ? 1 : 0;
  }
  s.mesh = std::move(mesh);
  s.neighbours = std::make_shared<const TetNeighbours>(complex.finiteNeighbours());
  s.values = std::move(values);
  s.iteration = iteration;
  s.energy = energy;
  return s;
}

OptimizationWorker3::OptimizationWorker3(Optimizer3Options options)
    : requestedOptions_(options), options_(options), builtOptions_(options) {
  checkOptions(options);
  thread_ = std::thread([this] { run(); });
}

OptimizationWorker3::OptimizationWorker3(TetComplex mesh, Optimizer3Options options)
    : OptimizationWorker3(options) {
  load(std::move(mesh)); // if it throws, the delegated-to constructor is done, so the destructor joins
}

OptimizationWorker3::~OptimizationWorker3() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    cancel_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

void OptimizationWorker3::play() {
  {
    std::lock_guard lock(mutex_);
    if (converged_)
      return;
    playing_ = true;
    stepsLeft_ = 0;
    vertexStepsLeft_ = 0;
  }
  wake_.notify_one();
}

void OptimizationWorker3::pause() {
  std::lock_guard lock(mutex_);
  playing_ = false;
  stepsLeft_ = 0;
  vertexStepsLeft_ = 0;
}

void OptimizationWorker3::step(int n) {
  if (n <= 0)
    return;
  {
    std::lock_guard lock(mutex_);
    playing_ = false;
    stepsLeft_ = addSteps(stepsLeft_, n);
  }
  wake_.notify_one();
}

void OptimizationWorker3::stepVertex() {
  {
    std::lock_guard lock(mutex_);
    playing_ = false;
    stepsLeft_ = 0;
    vertexStepsLeft_ = addSteps(vertexStepsLeft_, 1);
  }
  wake_.notify_one();
}

void OptimizationWorker3::reset() {
  SnapshotPtr3 released; // the old snapshot is freed outside the locks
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
    pending_.reset = true;
    pending_.shown = initialShared_ != nullptr;
    if (initialShared_) {
      restartStatusLocked();
      released = publishLocked(std::make_shared<Snapshot3>(*initialShared_), true, true);
    }
  }
  wake_.notify_one();
}

void OptimizationWorker3::load(TetComplex mesh) {
  checkMesh(mesh);
  std::optional<TetComplex> old; // a scene not yet taken by the worker is freed outside the lock
  SnapshotPtr3 oldInitial;
  {
    std::lock_guard lock(mutex_);
    ++generation_;
    hasScene_ = true;
    playing_ = false;
    stepsLeft_ = 0;
    vertexStepsLeft_ = 0;
    error_.clear();
    old = std::exchange(pending_.scene, std::move(mesh));
    pending_.shown = false;
    oldInitial = std::move(initialShared_); // the previous scene's: reset() must not show it any more
    initialShared_.reset();
    cancel_ = true;
  }
  wake_.notify_one();
}

void OptimizationWorker3::setOptions(const Optimizer3Options& options) {
  {
    std::lock_guard lock(mutex_);
    requestedOptions_ = options;
    pending_.options = options;
  }
  wake_.notify_one();
}

SnapshotPtr3 OptimizationWorker3::latest() const {
  return published_.latest();
}

WorkerStatus3 OptimizationWorker3::status() const {
  std::lock_guard lock(mutex_);
  WorkerStatus3 s;
  s.hasScene = hasScene_;
  s.playing = playing_;
  s.stepsLeft = stepsLeft_;
  s.phase = phase_;
  s.idle = !pending_.any() && phase_ == WorkerPhase::Idle &&
           !(ready_ && (playing_ || stepsLeft_ > 0 || vertexStepsLeft_ > 0));
  s.converged = converged_;
  s.iteration = iteration_;
  s.energy = energy_;
  s.initialEnergy = initialEnergy_;
  s.initialMinDihedralDeg = initialMinDihedral_;
  s.initialFracMinDihedralLt10 = initialFracLt10_;
  s.error = error_;
  return s;
}

std::vector<IterationSummary3> OptimizationWorker3::history() const {
  std::lock_guard lock(mutex_);
  return history_;
}

Optimizer3Options OptimizationWorker3::options() const {
  std::lock_guard lock(mutex_);
  return requestedOptions_;
}

// ---- the worker thread ----

void OptimizationWorker3::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] {
      return stop_ || pending_.any() || (ready_ && (playing_ || stepsLeft_ > 0 || vertexStepsLeft_ > 0));
    });
    if (stop_)
      return;
    const std::uint64_t generation = generation_;
    const bool commands = pending_.any();
    const bool vertexStep = !commands && vertexStepsLeft_ > 0;
    Pending taken;
    if (commands) {
      taken = std::exchange(pending_, Pending{});
      // Every cancel request so far came with a command taken here (or the
      // stop), so the state it abandons is about to be replaced.
      cancel_ = false;
      phase_ = WorkerPhase::Preparing;
    } else {
      if (vertexStep)
        --vertexStepsLeft_;
      else if (stepsLeft_ > 0)
        --stepsLeft_;
      phase_ = WorkerPhase::Iterating;
    }
    lock.unlock();
    try {
      if (commands)
        apply(std::move(taken), generation);
      else if (vertexStep)
        stepVertexOnce(generation);
      else
        iterateOnce(generation);
    } catch (const std::exception& e) {
      fail(e.what());
    } catch (...) {
      fail("unknown error in the optimisation thread");
    }
    lock.lock();
    phase_ = WorkerPhase::Idle;
  }
}

bool OptimizationWorker3::superseded(std::uint64_t generation) const {
  if (stop_)
    return true;
  std::lock_guard lock(mutex_);
  return generation_ != generation;
}

void OptimizationWorker3::apply(Pending pending, std::uint64_t generation) {
  if (pending.options) {
    try {
      checkOptions(*pending.options);
      options_ = *pending.options;
    } catch (const InputError& e) {
      std::lock_guard lock(mutex_);
      error_ = e.what();
    }
  }
  if (pending.scene || pending.reset) {
    restart(std::move(pending.scene), pending.shown && !pending.scene, generation);
    return;
  }
  if (optimizer_ && !sameOptions(options_, builtOptions_)) {
    optimizer_ = makeOptimizer(optimizer_->mesh());
    std::lock_guard lock(mutex_);
    converged_ = false;
  }
}

void OptimizationWorker3::restart(std::optional<TetComplex> scene, bool shown, std::uint64_t generation) {
  const bool newScene = scene.has_value();
  if (newScene) {
    // Free the old scene first: two large scenes need not be in memory together.
    optimizer_.reset();
    initialSnapshot_.reset();
    initialMesh_ = std::move(scene);
  }
  if (!initialMesh_)
    return;
  // A reset at iteration 0 keeps the optimiser: a rebuild would hold up the
  // next play for no change.
  const bool keep = !newScene && pristine_ && optimizer_ && sameOptions(options_, builtOptions_);
  if (!keep) {
    optimizer_.reset();
    std::lock_guard lock(mutex_);
    if (generation_ == generation)
      ready_ = false;
  }
  done_ = 0;
  // Show iteration 0 before the slow rebuild whenever its snapshot is known.
  auto publishInitial = [&] {
    auto copy = std::make_shared<Snapshot3>(*initialSnapshot_);
    SnapshotPtr3 released;
    std::lock_guard lock(mutex_);
    if (generation_ != generation)
      return;
    initialEnergy_ = initialSnapshot_->energy;
    initialMinDihedral_ = initialSnapshot_->quality.dihedralMinDeg;
    initialFracLt10_ = initialSnapshot_->quality.fracMinDihedralLt10;
    restartStatusLocked();
    released = publishLocked(std::move(copy), true, true);
  };
  if (initialSnapshot_ && !shown)
    publishInitial();
  if (!keep) {
    if (superseded(generation))
      return;
    optimizer_ = makeOptimizer(*initialMesh_);
  }
  pristine_ = true;
  if (!initialSnapshot_) {
    if (superseded(generation))
      return;
    auto first = std::make_shared<Snapshot3>(makeSnapshot3(*initialMesh_, 0, optimizer_->energy()));
    first->initialHistogram =
        std::make_shared<const std::vector<std::size_t>>(first->quality.dihedralHistogram);
    initialSnapshot_ = first;
    publishInitial();
  }
  lastPublishedMesh_ = initialSnapshot_->mesh;
  lastPublishedLast_.reset();
  std::lock_guard lock(mutex_);
  if (generation_ != generation)
    return;
  initialShared_ = initialSnapshot_;
  ready_ = true;
}

void OptimizationWorker3::iterateOnce(std::uint64_t generation) {
  pristine_ = false; // even a cancelled iteration leaves its mark (the L-BFGS memory)
  const IterationRecord3 record = optimizer_->iterate();
  if (record.cancelled || superseded(generation))
    return; // a reset, load or the stop is pending, and it discards this state
  ++done_;
  {
    std::lock_guard lock(mutex_);
    phase_ = WorkerPhase::Publishing;
  }
  // The snapshot takes longer than a reset may wait at 10^5 vertices (half a
  // second): it stops when the flag is raised, and is dropped.
  auto snapshot =
      std::make_shared<Snapshot3>(makeSnapshot3(optimizer_->mesh(), done_, record.energy, &cancel_));
  if (superseded(generation) || cancel_)
    return;
  snapshot->last = record;
  publishState(std::move(snapshot), &record, generation);
}

void OptimizationWorker3::stepVertexOnce(std::uint64_t generation) {
  if (optimizer_->options().scheme != Scheme::Thesis) {
    // Refused before anything changed: reported, the optimiser stays.
    std::lock_guard lock(mutex_);
    error_ = "Step vertex needs the thesis scheme: the fast scheme moves all vertices at once";
    vertexStepsLeft_ = 0;
    return;
  }
  pristine_ = false;
  const VertexStep3 step = optimizer_->stepVertex();
  if (step.iteration.cancelled || superseded(generation))
    return;
  if (step.iterationDone)
    ++done_;
  {
    std::lock_guard lock(mutex_);
    phase_ = WorkerPhase::Publishing;
  }
  auto snapshot =
      std::make_shared<Snapshot3>(makeSnapshot3(optimizer_->mesh(), done_, optimizer_->energy(), &cancel_));
  if (superseded(generation) || cancel_)
    return;
  snapshot->vertexStep = step;
  snapshot->vertexStep.iteration = {}; // the record goes in `last`
  snapshot->verticesDone = optimizer_->verticesDoneThisIteration();
  if (step.iterationDone)
    snapshot->last = step.iteration;
  else if (lastPublishedLast_)
    snapshot->last = *lastPublishedLast_; // the last whole iteration's
  publishState(std::move(snapshot), step.iterationDone ? &step.iteration : nullptr, generation);
}

void OptimizationWorker3::publishState(std::shared_ptr<Snapshot3> snapshot, const IterationRecord3* record,
                                       std::uint64_t generation) {
  const bool converged = optimizer_->converged();
  snapshot->initialHistogram = initialSnapshot_->initialHistogram;
  // Versions: compare with what was published last (a few ms against the
  // iteration), so an unchanged part is not uploaded again.
  const bool flipped = !lastPublishedMesh_ || lastPublishedMesh_->tets != snapshot->mesh->tets;
  const bool moved = !lastPublishedMesh_ || lastPublishedMesh_->points != snapshot->mesh->points;
  const std::shared_ptr<const TetMesh> published = snapshot->mesh;
  const IterationRecord3 last = snapshot->last;
  SnapshotPtr3 released;
  {
    std::lock_guard lock(mutex_);
    if (generation_ != generation)
      return;
    if (record) {
      history_.push_back({done_, record->energy, record->maxDisplacement, record->flips, record->stuckRepairs,
                          record->seconds, snapshot->quality.dihedralMinDeg,
                          snapshot->quality.fracMinDihedralLt10});
      iteration_ = done_;
      energy_ = record->energy;
      converged_ = converged;
      if (converged)
        playing_ = false;
    }
    released = publishLocked(std::move(snapshot), moved, flipped);
  }
  lastPublishedMesh_ = published;
  lastPublishedLast_ = last;
}

void OptimizationWorker3::fail(const std::string& message) {
  // The optimiser may be mid-iteration: only a reset or load makes it usable again.
  optimizer_.reset();
  pristine_ = false;
  std::lock_guard lock(mutex_);
  error_ = message;
  playing_ = false;
  stepsLeft_ = 0;
  ready_ = false;
}

std::unique_ptr<Optimizer3> OptimizationWorker3::makeOptimizer(TetComplex mesh) {
  auto optimizer = std::make_unique<Optimizer3>(std::move(mesh), options_);
  optimizer->setCancelFlag(&cancel_);
  builtOptions_ = options_;
  return optimizer;
}

void OptimizationWorker3::restartStatusLocked() {
  history_.clear();
  iteration_ = 0;
  energy_ = initialEnergy_;
  converged_ = false;
}

SnapshotPtr3 OptimizationWorker3::publishLocked(std::shared_ptr<Snapshot3> snapshot, bool moved,
                                                bool flipped) {
  return published_.publish(std::move(snapshot), moved, flipped);
}

} // namespace vdt
