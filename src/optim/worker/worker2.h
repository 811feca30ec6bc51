#pragma once
// The optimisation thread of the viewer (DESIGN.md, Threads). One worker
// thread owns an Optimizer2 and publishes an immutable Snapshot2 after each
// iteration; the UI thread takes the newest with latest() and sends commands.
// No call here waits for an iteration: every lock is held only for
// bookkeeping, never while the optimiser or the snapshot builder runs.
#include "core/tri/mesh2.h"
#include "core/tri/snapshot2.h"
#include "optim/scheme/optimizer2.h"
#include "optim/worker/worker_common.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <variant>
#include <vector>

namespace vdt {

// One row of the run's history (history.csv's columns). Iteration 0, the
// starting mesh, is not a row: its energy is WorkerStatus2::initialEnergy.
struct IterationSummary2 {
  int iteration = 0; // 1-based
  double energy = 0.0;
  double maxDisplacement = 0.0;
  std::size_t flips = 0;
  double seconds = 0.0;
  // The smallest interior angle after the iteration: the worker's own, so the
  // plot has every iteration, also those no frame showed.
  double minAngleDeg = 0.0;
};

struct WorkerStatus2 {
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
  double initialMinAngleDeg = 0.0;
  std::string error; // the last error raised inside the worker; cleared by reset() and load()
};

class OptimizationWorker2 {
public:
  // A worker with no scene: latest() stays null until load().
  explicit OptimizationWorker2(Optimizer2Options options = {});
  // load(mesh) at once. Throws InputError for a mesh load() refuses.
  explicit OptimizationWorker2(std::unique_ptr<Mesh2> mesh, Optimizer2Options options = {});
  explicit OptimizationWorker2(const Mesh2& mesh, Optimizer2Options options = {});
  // Abandons the iteration in flight (through the optimiser's cancel flag)
  // and joins the thread.
  ~OptimizationWorker2();
  OptimizationWorker2(const OptimizationWorker2&) = delete;
  OptimizationWorker2& operator=(const OptimizationWorker2&) = delete;

  // Iterate until pause() or convergence. Ignored while converged: the
  // optimiser would only repeat its last step (step() still iterates).
  void play();
  // Stop after the iteration in flight, which completes and is published, so
  // the run stays a sequence of whole iterations.
  void pause();
  // Exactly n more iterations, then pause. Stops play.
  void step(int n = 1);
  // Thesis scheme: move the next vertex only (for teaching: the snapshot
  // names the vertex, where it came from and the edges its flips changed).
  // Stops play. The last vertex of an iteration completes the iteration.
  void stepVertex();
  // Back to iteration 0 of the current scene, paused. The iteration-0
  // snapshot is published before reset() returns (from a copy prepared in
  // advance) except right after load(), when the worker publishes it itself;
  // the iteration in flight is abandoned and nothing from it is published.
  void reset();
  // A new scene, reset to it. A mesh with no triangles or with a coordinate
  // that is not finite throws InputError here; the worker never sees it.
  // The iteration in flight is abandoned, but latest() shows the old scene
  // until the new one's optimiser and iteration-0 snapshot are built (phase
  // Preparing): that is work in proportion to the mesh, not a wait.
  // OpenMesh has no real move (a "move" copies), so the unique_ptr overload
  // is the one that costs the caller no copy.
  void load(std::unique_ptr<Mesh2> mesh);
  void load(const Mesh2& mesh);
  // Takes effect from the next iteration. Optimizer2 fixes its options at
  // construction, so a change (of any field) rebuilds it from the current
  // mesh: iteration numbers go on, the L-BFGS memory starts empty. Invalid
  // values (step or tol not finite, tol or threads negative) are reported in
  // status().error and the options in force stay.
  void setOptions(const Optimizer2Options& options);
  // Publish at most once per interval while playing or stepping; the state
  // where the worker stops is always published. 0 (the default): after every
  // iteration. Skipped iterations still appear in history() and the snapshot
  // versions, but a snapshot's flippedEdges are those of its own iteration.
  void setPublishInterval(std::chrono::duration<double> interval);

  // The newest snapshot, or null before the first scene is ready.
  SnapshotPtr2 latest() const;
  WorkerStatus2 status() const;
  std::vector<IterationSummary2> history() const;
  Optimizer2Options options() const; // as last requested

private:
  struct LoadCommand {
    std::unique_ptr<Mesh2> mesh;
  };
  struct ResetCommand {
    bool shown = false; // reset() already published the iteration-0 snapshot
  };
  struct OptionsCommand {
    Optimizer2Options options;
  };
  using Command = std::variant<LoadCommand, ResetCommand, OptionsCommand>;
  using Clock = std::chrono::steady_clock;

  void run();
  void applyCommands(std::vector<Command> commands, std::uint64_t generation);
  void restart(std::unique_ptr<Mesh2> scene, bool shown, std::uint64_t generation);
  void publishRestart(std::shared_ptr<Snapshot2> snapshot, std::uint64_t generation);
  void prepareSpare(std::uint64_t generation);
  void iterateOnce(std::uint64_t generation);
  void stepVertexOnce(std::uint64_t generation);
  void publishCurrent(std::uint64_t generation);
  void fail(const std::string& message);
  std::unique_ptr<Optimizer2> makeOptimizer(const Mesh2& mesh);

  // Under mutex_.
  void restartStatusLocked();
  SnapshotPtr2 publishLocked(std::shared_ptr<Snapshot2> snapshot, bool moved, bool flipped);

  // Shared with the UI thread, under mutex_. The generation counts reset()
  // and load() calls: the worker tags its work with the generation it
  // started under and drops any result whose generation is no longer current.
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<Command> queue_;
  std::uint64_t generation_ = 0;
  bool hasScene_ = false;
  bool playing_ = false;
  int stepsLeft_ = 0;
  int vertexStepsLeft_ = 0;
  bool unpublished_ = false; // an iteration is done whose state latest() does not show yet
  WorkerPhase phase_ = WorkerPhase::Idle;
  bool converged_ = false;
  int iteration_ = 0;
  double energy_ = 0.0;
  double initialEnergy_ = 0.0;
  double initialMinAngleDeg_ = 0.0;
  std::string error_;
  std::vector<IterationSummary2> history_;
  Optimizer2Options requestedOptions_;
  Clock::duration publishInterval_{0};
  // Copy of the scene's iteration-0 snapshot, so reset() can publish it at
  // once; null while the worker has yet to make one for the current scene.
  std::shared_ptr<Snapshot2> spare_;
  SnapshotSlot<Snapshot2> published_; // its versions under mutex_

  // Set (under mutex_) by reset(), load() and the destructor; the worker
  // clears it when it takes the queue, so a set flag always has a command
  // (or the stop) behind it that discards the abandoned state.
  std::atomic<bool> cancel_{false};
  std::atomic<bool> stop_{false};

  // The worker thread's own state.
  std::unique_ptr<Mesh2> initialMesh_;
  std::shared_ptr<const Snapshot2> initialSnapshot_;
  std::unique_ptr<Optimizer2> optimizer_;
  Optimizer2Options options_;      // in force
  Optimizer2Options builtOptions_; // those optimizer_ was built with
  bool broken_ = false;            // an exception left the optimiser unusable until reset() or load()
  bool pristine_ = false;          // optimizer_ is as built from the initial mesh: no iterate() since
  int done_ = 0;                   // iterations since iteration 0
  bool movedSincePublish_ = false;
  bool flippedSincePublish_ = false;
  std::vector<int> lastFlippedEdges_;
  struct MovedVertex {
    int vertex = -1;
    glm::dvec2 from{0.0}, to{0.0};
  };
  MovedVertex lastVertexStep_; // the vertex step to show in the next snapshot
  Clock::time_point lastPublish_{};

  std::thread thread_; // last: starts after every member above exists
};

} // namespace vdt
