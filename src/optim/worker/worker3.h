#pragma once
// The optimisation thread of the 3D viewer: the counterpart of worker2.h,
// simpler where 3D needs less (no vertex stepping, no publish interval) but
// with the same guarantees. One worker thread owns an Optimizer3 and
// publishes an immutable Snapshot3 after each iteration; the UI thread takes
// the newest with latest() and sends commands. No call here waits for an
// iteration: every lock is held only for bookkeeping, never while the
// optimiser or the snapshot builder runs. reset(), load() and the destructor
// abandon the iteration in flight through the optimiser's cancel flag.
#include "core/tet/tet_complex.h"
#include "optim/scheme/optimizer3.h"
#include "optim/worker/snapshot3.h"
#include "optim/worker/worker_common.h"

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace vdt {

// One row of the run's history. Iteration 0, the starting mesh, is not a
// row: its values are in WorkerStatus3.
struct IterationSummary3 {
  int iteration = 0; // 1-based
  double energy = 0.0;
  double maxDisplacement = 0.0;
  std::size_t flips = 0; // 2-3 + 3-2 + 4-4
  std::size_t stuckRepairs = 0;
  double seconds = 0.0;
  double minDihedralDeg = 0.0; // the state after the iteration
  double fracMinDihedralLt10 = 0.0;
};

struct WorkerStatus3 {
  bool hasScene = false;
  bool playing = false; // play() in effect: iterating until pause() or convergence
  int stepsLeft = 0;    // iterations still owed to step()
  WorkerPhase phase = WorkerPhase::Idle;
  // Nothing is running, queued or waiting to be published: latest() is the
  // worker's current state and history() ends at it.
  bool idle = true;
  bool converged = false;
  int iteration = 0;          // iterations done since the scene's iteration 0 (= history length)
  double energy = 0.0;        // after iteration `iteration`
  double initialEnergy = 0.0; // at iteration 0
  double initialMinDihedralDeg = 0.0;
  double initialFracMinDihedralLt10 = 0.0;
  std::string error; // the last error raised inside the worker; cleared by reset() and load()
};

// The snapshot of a complex as it is (per-tet values, quality summary);
// versions and the iteration-0 histogram are left for the publisher.
// A raised *cancel (may be null) cuts the work short: the snapshot is then
// incomplete and must be dropped.
Snapshot3 makeSnapshot3(const TetComplex& mesh, int iteration, double energy,
                        const std::atomic<bool>* cancel = nullptr);

class OptimizationWorker3 {
public:
  // A worker with no scene: latest() stays null until load().
  explicit OptimizationWorker3(Optimizer3Options options = {});
  // load(mesh) at once. Throws InputError for a mesh load() refuses.
  explicit OptimizationWorker3(TetComplex mesh, Optimizer3Options options = {});
  // Abandons the iteration in flight and joins the thread.
  ~OptimizationWorker3();
  OptimizationWorker3(const OptimizationWorker3&) = delete;
  OptimizationWorker3& operator=(const OptimizationWorker3&) = delete;

  // Iterate until pause() or convergence; ignored while converged.
  void play();
  // Stop after the iteration in flight, which completes and is published.
  void pause();
  // Exactly n more iterations, then pause. Stops play.
  void step(int n = 1);
  // Thesis scheme: move the next interior vertex only, and publish the
  // state with the step (Snapshot3::vertexStep). Stops play. Under the fast
  // scheme it is refused in status().error.
  void stepVertex();
  // Back to iteration 0 of the current scene, paused. Once the worker has
  // built the scene's iteration-0 snapshot, reset() publishes it before it
  // returns; the iteration in flight is abandoned and nothing from it is
  // published.
  void reset();
  // A new scene, reset to it. A complex with no finite tet or a coordinate
  // that is not finite throws InputError here. latest() shows the old scene
  // until the new one's optimiser and iteration-0 snapshot are built.
  void load(TetComplex mesh);
  // Takes effect from the next iteration: Optimizer3 fixes its options at
  // construction, so a change rebuilds it from the current mesh (iteration
  // numbers go on, the L-BFGS memory starts empty). Invalid values are
  // reported in status().error and the options in force stay.
  void setOptions(const Optimizer3Options& options);

  // The newest snapshot, or null before the first scene is ready.
  SnapshotPtr3 latest() const;
  WorkerStatus3 status() const;
  std::vector<IterationSummary3> history() const;
  Optimizer3Options options() const; // as last requested

private:
  // Commands the worker has yet to apply; any number of them fold into one.
  struct Pending {
    std::optional<TetComplex> scene;
    bool reset = false;
    bool shown = false; // reset() already published the iteration-0 snapshot
    std::optional<Optimizer3Options> options;
    bool any() const { return scene || reset || options; }
  };

  void run();
  void apply(Pending pending, std::uint64_t generation);
  void restart(std::optional<TetComplex> scene, bool shown, std::uint64_t generation);
  void iterateOnce(std::uint64_t generation);
  void stepVertexOnce(std::uint64_t generation);
  // Publishes the optimiser's state as iteration done_ (record: the
  // iteration that produced it, when it just finished one).
  void publishState(std::shared_ptr<Snapshot3> snapshot, const IterationRecord3* record,
                    std::uint64_t generation);
  void fail(const std::string& message);
  std::unique_ptr<Optimizer3> makeOptimizer(TetComplex mesh);
  bool superseded(std::uint64_t generation) const;

  // Under mutex_.
  void restartStatusLocked();
  SnapshotPtr3 publishLocked(std::shared_ptr<Snapshot3> snapshot, bool moved, bool flipped);

  // Shared with the UI thread, under mutex_. The generation counts reset()
  // and load() calls: the worker tags its work with the generation it
  // started under and drops any result whose generation is no longer current.
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  Pending pending_;
  std::uint64_t generation_ = 0;
  bool hasScene_ = false;
  bool ready_ = false; // the worker has a usable optimiser for the current scene
  bool playing_ = false;
  int stepsLeft_ = 0;
  int vertexStepsLeft_ = 0;
  WorkerPhase phase_ = WorkerPhase::Idle;
  bool converged_ = false;
  int iteration_ = 0;
  double energy_ = 0.0;
  double initialEnergy_ = 0.0;
  double initialMinDihedral_ = 0.0;
  double initialFracLt10_ = 0.0;
  std::string error_;
  std::vector<IterationSummary3> history_;
  Optimizer3Options requestedOptions_;
  // The current scene's iteration-0 snapshot, once the worker has built it:
  // reset() republishes a copy (a few pointers) at once.
  SnapshotPtr3 initialShared_;
  SnapshotSlot<Snapshot3> published_; // its versions under mutex_

  // Set (under mutex_) by reset(), load() and the destructor; the worker
  // clears it when it takes the pending commands, so a set flag always has
  // a command (or the stop) behind it that discards the abandoned state.
  std::atomic<bool> cancel_{false};
  std::atomic<bool> stop_{false};

  // The worker thread's own state.
  std::optional<TetComplex> initialMesh_;
  SnapshotPtr3 initialSnapshot_;
  std::shared_ptr<const TetMesh> lastPublishedMesh_;  // to tell what the next snapshot changes
  std::optional<IterationRecord3> lastPublishedLast_; // the last whole iteration's record, for vertex steps
  std::unique_ptr<Optimizer3> optimizer_;
  Optimizer3Options options_;      // in force
  Optimizer3Options builtOptions_; // those optimizer_ was built with
  bool pristine_ = false;          // optimizer_ is as built from the initial mesh
  int done_ = 0;                   // iterations since iteration 0

  std::thread thread_; // last: starts after every member above exists
};

} // namespace vdt
