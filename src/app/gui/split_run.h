#pragma once
// The split view's second run (viewer.h, --split): a second optimisation
// worker on the same scene as the window's first, with another energy, and
// what the window took of it this frame. WorkerSession owns it while the
// split view is on and hands it the run commands it gives the first.
#include "optim/scheme/scheme.h"
#include "optim/worker/optimization_worker.h"

#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace vdt {

// Whether `snapshot`, what a window shows of `worker`, is iteration
// `iteration` (or the earlier one the run converged at) with nothing left
// to run; the steps still owed after convergence are dropped (they would
// change nothing). For both runs of a split view (WorkerSession).
// `idle()` is asked after that.
template <class Worker, class Snapshot, class Idle>
bool showsFinishedIteration(Worker& worker, const Snapshot& snapshot, Idle&& idle, int iteration) {
  const WorkerStatus s = worker.status();
  if (s.converged && s.stepsLeft > 0)
    worker.pause();
  return idle() && snapshot && s.stepsLeft == 0 &&
         (snapshot->iteration == iteration || (s.converged && snapshot->iteration == s.iteration));
}

template <class Worker> struct SplitRun {
  using Options = typename Worker::Options;
  using Mesh = typename Worker::Mesh;

  // Starts on `scene` with the first run's `options` but its own energy.
  SplitRun(Energy energy_, const Options& options, std::shared_ptr<const Mesh> scene) : energy(energy_) {
    setOptions(options);
    worker.load(std::move(scene));
  }

  // The first run's options, with this run's energy.
  void setOptions(Options options) {
    options.energy = energy;
    worker.setOptions(options);
  }

  // The worker's newest state, taken once for the whole frame.
  void fetch() {
    snapshot = worker.latest();
    status = worker.status();
    history = worker.history();
  }

  // Nothing will change without input (see WorkerSession::idle).
  bool idle() const { return worker.status().idle && worker.latest() == snapshot; }

  // The frame shows iteration `iteration`, or the earlier one the run
  // converged at (the steps still owed are then dropped).
  bool showsFinished(int iteration) {
    return showsFinishedIteration(
        worker, snapshot, [this] { return idle(); }, iteration);
  }

  // Still something to do for a paced run (WorkerSession::fetchWorkerState).
  bool runnable() const { return !status.converged && status.hasScene && status.error.empty(); }

  const Energy energy;
  Worker worker;
  std::decay_t<decltype(std::declval<const Worker&>().latest())> snapshot;
  WorkerStatus status;
  std::vector<HistoryRow> history;
};

} // namespace vdt
