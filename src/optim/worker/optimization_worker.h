#pragma once
// The optimisation thread of the visualiser (DESIGN.md, Threads), one design
// for both dimensions. One worker thread owns an optimiser and publishes an
// immutable snapshot after each iteration (or thesis vertex step); the UI
// thread takes the newest with latest() and sends commands. No call here
// waits for an iteration: every lock is held only for bookkeeping, never
// while the optimiser or the snapshot builder runs. reset(), load() and the
// destructor abandon the iteration in flight through the optimiser's cancel
// flag.
//
// A dimension (worker2.h, worker3.h) gives its Optimizer (with its Mesh,
// Options, Record and Step types and a static checkMesh) and its Snapshot,
// which builds itself from the optimiser's mesh (Snapshot::of), measures the
// history row of the iteration that left the mesh as it is
// (Snapshot::historyRow) and compares its mesh state with another's
// (samePositions, sameConnectivity).
// The worker is defined in optimization_worker_impl.h and instantiated by
// worker2.cpp and worker3.cpp.
#include "optim/scheme/run_history.h"
#include "optim/worker/snapshot_slot.h"
#include "optim/worker/timeline.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace vdt {

enum class WorkerPhase {
  Idle,       // asleep on the condition variable
  Preparing,  // building the optimiser and the iteration-0 snapshot of a scene, or applying new options
  Iterating,  // inside the optimiser's iterate() or stepVertex()
  Publishing, // building the snapshot of the iteration just done
};

struct WorkerStatus {
  bool hasScene = false;
  bool playing = false; // play() in effect: iterating until pause() or convergence
  int stepsLeft = 0;    // iterations still owed to step()
  WorkerPhase phase = WorkerPhase::Idle;
  // Nothing is running, queued or waiting to be published: latest() is the
  // worker's current state and history() ends at it.
  bool idle = true;
  bool converged = false;
  std::string stopReason; // why it converged (scheme.h's stopReasonText), empty while it has not
  int iteration = 0;      // iterations done since the scene's iteration 0 (= history length)
  double energy = 0.0;    // after iteration `iteration`
  HistoryRow initial;     // the scene's iteration 0: its energy and quality (the plots' first point)
  std::string error;      // the last error raised inside the worker; cleared by reset() and load()
  // latest() shows a past state of the timeline (showFrame), not the newest:
  // play, step, a vertex step or a drag branch the run from it.
  bool viewingPast = false;
  std::uint64_t shownFrame = 0;      // the timeline frame latest() shows
  std::uint64_t timelineVersion = 0; // bumped whenever timeline() changes
};

// stepsLeft + n, saturating at INT_MAX: step(n) calls add up.
inline int addSteps(int stepsLeft, int n) {
  return n > std::numeric_limits<int>::max() - stepsLeft ? std::numeric_limits<int>::max() : stepsLeft + n;
}

template <class Optimizer, class Snapshot> class OptimizationWorker {
public:
  using Mesh = typename Optimizer::Mesh;
  using Options = typename Optimizer::Options;
  using Record = typename Optimizer::Record;
  using Step = typename Optimizer::Step;
  using Vec = decltype(Step{}.from);
  using SnapshotPtr = std::shared_ptr<const Snapshot>;
  using SchemeState = typename Optimizer::SchemeState;
  using Line = Timeline<Mesh, Vec, Record, Step, SchemeState, Options>;

  // A worker with no scene: latest() stays null until load().
  explicit OptimizationWorker(Options options = {});
  // load(mesh) at once. Throws InputError for a mesh load() refuses.
  explicit OptimizationWorker(const Mesh& mesh, Options options = {});
  explicit OptimizationWorker(Mesh&& mesh, Options options = {});
  explicit OptimizationWorker(std::unique_ptr<Mesh> mesh, Options options = {});
  // Abandons the iteration in flight and joins the thread.
  ~OptimizationWorker();
  OptimizationWorker(const OptimizationWorker&) = delete;
  OptimizationWorker& operator=(const OptimizationWorker&) = delete;

  // Iterate until pause() or convergence. Ignored while converged: the
  // optimiser would only repeat its last step (step() still iterates).
  void play();
  // Stop after the iteration in flight, which completes and is published, so
  // the run stays a sequence of whole iterations.
  void pause();
  // Exactly n more iterations, then pause. Stops play.
  void step(int n = 1);
  // Thesis scheme: move the next interior vertex only, and publish the state
  // with the step (Snapshot::vertexStep). Stops play. The last vertex of an
  // iteration completes the iteration. Under the fast scheme it is refused
  // in status().error.
  void stepVertex();
  // Interior vertex v towards `to` by hand (a drag in the window): moved as
  // far as keeps its simplices positive, flips around it, published with
  // the step (Snapshot::vertexStep: where it went, its flips, the energy
  // change). Stops play. A drag faster than the worker folds into one move
  // to the newest position.
  void dragVertex(std::uint32_t v, const Vec& to);
  // Back to iteration 0 of the current scene, paused. Once the worker has
  // built the scene's iteration-0 snapshot, reset() publishes it before it
  // returns (from a copy the worker prepared); the iteration in flight is
  // abandoned and nothing from it is published.
  void reset();
  // A new scene, reset to it. A mesh that Optimizer::checkMesh refuses
  // throws InputError here: the worker never sees it. The iteration in
  // flight is abandoned, but latest() shows the old scene until the new
  // one's optimiser and iteration-0 snapshot are built (phase Preparing):
  // work in proportion to the mesh, not a wait. OpenMesh has no real move (a "move" copies), so
  // the pointer overloads are those that never copy a 2D mesh; the shared
  // one keeps the caller's scene as this worker's iteration 0 (the split
  // view's two workers and the window share one).
  void load(const Mesh& mesh);
  void load(Mesh&& mesh);
  void load(std::unique_ptr<Mesh> mesh);
  void load(std::shared_ptr<const Mesh> mesh);
  // Takes effect from the next iteration. An optimiser fixes its options at
  // construction, so a change (of any field) rebuilds it from the current
  // mesh: iteration numbers go on, the L-BFGS memory starts empty. Invalid
  // values (checkOptions) are reported in status().error and the options in
  // force stay.
  void setOptions(const Options& options);
  // The timeline (timeline.h): every state since the scene's iteration 0.
  // showFrame publishes the state of frame `id` (or the nearest earlier one
  // kept) and pauses; the newest frame is the run's own state again. While
  // a past frame is shown, play(), step(), stepVertex() and dragVertex()
  // branch from it: the frames after it and their history are dropped, and
  // the optimiser goes on from that state (with the options now in force;
  // with the same options as then, the scheme's own state too, so a thesis
  // run repeats itself exactly). resumeHere() branches without iterating.
  void showFrame(std::uint64_t id);
  void resumeHere();
  // The timeline's memory budget in bytes (thins at once if passed).
  void setTimelineBudget(std::size_t bytes);
  TimelineInfo timeline() const;

  // Publish at most once per interval while playing or stepping; the state
  // where the worker stops is always published. 0 (the default): after every
  // iteration. Skipped iterations still appear in history() and the snapshot
  // versions, and a snapshot shows the flips of its own iteration.
  void setPublishInterval(std::chrono::duration<double> interval);

  // The newest snapshot, or null before the first scene is ready.
  SnapshotPtr latest() const;
  WorkerStatus status() const;
  std::vector<HistoryRow> history() const; // iteration 1 first
  Options options() const;                 // as last requested

private:
  // Commands the worker has yet to apply; any number of them fold into one:
  // the last scene, one restart for any number of resets, the last options.
  struct Pending {
    std::shared_ptr<const Mesh> scene;
    bool reset = false;
    bool shown = false; // reset() already published the iteration-0 snapshot
    std::optional<Options> options;
    std::optional<std::uint64_t> show; // a timeline frame to show
    bool resume = false;               // branch from the frame shown
    std::optional<std::size_t> budget; // the timeline's new budget
    bool any() const { return scene || reset || options || show || resume || budget; }
  };
  using Clock = std::chrono::steady_clock;

  void run();
  void apply(Pending pending, std::uint64_t generation);
  void restart(std::shared_ptr<const Mesh> scene, bool shown, std::uint64_t generation);
  void publishInitial(std::uint64_t generation);
  void iterateOnce(std::uint64_t generation);
  void stepVertexOnce(std::uint64_t generation);
  void dragVertexOnce(std::uint32_t v, const Vec& to, std::uint64_t generation);
  void publishCurrent(std::uint64_t generation);
  // The optimiser's state as iteration done_: `shown` gives the flips it
  // shows, `step` the vertex step that made it (may be null). Null when
  // cancelled.
  std::shared_ptr<Snapshot> build(const Record& shown, const Step* step);
  // The same for a state of the timeline.
  std::shared_ptr<Snapshot> build(const Mesh& mesh, int iteration, double energy, const Record& shown,
                                  const Step* step, const Record& last, std::size_t verticesDone);
  // The optimiser's state becomes the timeline's newest frame.
  void recordFrame(const Record& shown, const Step* step, bool drag);
  void showFrameOnce(std::uint64_t id, std::uint64_t generation);
  // The frame shown becomes the run's state: see showFrame.
  void branch(std::uint64_t generation);
  void timelineChangedLocked();
  // Makes `snapshot` the latest unless superseded, versions bumped for what
  // differs from the state the worker published before it.
  void publish(std::shared_ptr<Snapshot> snapshot, std::uint64_t generation);
  // Under mutex_: `snapshot` becomes the latest, with the versions bumped as
  // told; returns the one it replaces, to be freed outside the lock.
  SnapshotPtr publishLocked(std::shared_ptr<Snapshot> snapshot, bool moved, bool flipped);
  void fail(const std::string& message);
  std::unique_ptr<Optimizer> makeOptimizer(const Mesh& mesh);
  bool superseded(std::uint64_t generation) const;
  void restartStatusLocked();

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
  std::optional<std::pair<std::uint32_t, Vec>> drag_; // the newest drag not yet done
  bool unpublished_ = false; // an iteration is done whose state latest() does not show yet
  WorkerPhase phase_ = WorkerPhase::Idle;
  bool converged_ = false;
  const char* stopReason_ = ""; // with converged_
  int iteration_ = 0;
  double energy_ = 0.0;
  HistoryRow initial_;
  std::string error_;
  std::vector<HistoryRow> history_;
  bool viewingPast_ = false;
  std::uint64_t shownFrame_ = 0;
  TimelineInfo timelineInfo_;
  std::uint64_t timelineVersion_ = 0;
  Options requestedOptions_;
  Clock::duration publishInterval_{0};
  // A copy of the scene's iteration-0 snapshot, made by the worker, so that
  // reset() can publish it at once; null until the worker has finished with
  // the scene's last reset or load.
  std::shared_ptr<Snapshot> spare_;
  SnapshotSlot<Snapshot> published_;

  // Set (under mutex_) by reset(), load() and the destructor; the worker
  // clears it when it takes the pending commands, so a set flag always has
  // a command (or the stop) behind it that discards the abandoned state.
  std::atomic<bool> cancel_{false};
  std::atomic<bool> stop_{false};

  // The worker thread's own state.
  std::shared_ptr<const Mesh> initialMesh_; // never changed: shared, read by the optimisers built from it
  std::shared_ptr<const Snapshot> initialSnapshot_;
  HistoryRow initialRow_;
  std::unique_ptr<Optimizer> optimizer_;
  Options options_;           // in force
  Options builtOptions_;      // those optimizer_ was built with
  bool pristine_ = false;     // optimizer_ is as built from the initial mesh: no iterate() since
  int done_ = 0;              // iterations since iteration 0
  Record lastRecord_;         // the last whole iteration's, for the snapshots of vertex steps
  SnapshotPtr lastPublished_; // what the versions of the next snapshot compare against
  Line timeline_;
  std::optional<std::uint64_t> viewed_; // the past frame shown, if one is
  Clock::time_point lastPublish_{};

  std::thread thread_; // last: starts after every member above exists
};

} // namespace vdt
