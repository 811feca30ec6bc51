#pragma once
// The timeline part of optimization_worker_impl.h (timeline.h): showing a
// past state, branching the run from it, the budget, and recording each
// state. Included by optimization_worker_impl.h.
#include "optim/worker/optimization_worker.h"

namespace vdt {

template <class Optimizer, class Snapshot>
void OptimizationWorker<Optimizer, Snapshot>::showFrame(std::uint64_t id) {
  {
    std::lock_guard lock(mutex_);
    if (!hasScene_)
      return;
    playing_ = false;
    stepsLeft_ = 0;
    vertexStepsLeft_ = 0;
    drag_.reset();
    pending_.show = id;
    pending_.resume = false;
  }
  wake_.notify_one();
}

template <class Optimizer, class Snapshot> void OptimizationWorker<Optimizer, Snapshot>::resumeHere() {
  {
    std::lock_guard lock(mutex_);
    pending_.resume = true;
  }
  wake_.notify_one();
}

template <class Optimizer, class Snapshot>
void OptimizationWorker<Optimizer, Snapshot>::setTimelineBudget(std::size_t bytes) {
  {
    std::lock_guard lock(mutex_);
    pending_.budget = bytes;
  }
  wake_.notify_one();
}

template <class Optimizer, class Snapshot>
TimelineInfo OptimizationWorker<Optimizer, Snapshot>::timeline() const {
  std::lock_guard lock(mutex_);
  return timelineInfo_;
}

template <class Optimizer, class Snapshot>
void OptimizationWorker<Optimizer, Snapshot>::recordFrame(const Record& shown, const Step* step, bool drag) {
  typename Line::Frame frame;
  frame.mark.iteration = done_;
  frame.mark.verticesDone = optimizer_->verticesDoneThisIteration();
  frame.mark.drag = drag;
  frame.mark.energy = optimizer_->energy();
  frame.last = lastRecord_;
  frame.shown = shown;
  if (step) {
    frame.step = *step;
    frame.step.iteration = {};
  }
  frame.scheme = optimizer_->schemeState();
  frame.options = options_;
  const std::uint64_t id = timeline_.record(optimizer_->mesh(), std::move(frame), viewed_);
  std::lock_guard lock(mutex_);
  if (!viewed_)
    shownFrame_ = id;
  timelineChangedLocked();
}

template <class Optimizer, class Snapshot>
void OptimizationWorker<Optimizer, Snapshot>::timelineChangedLocked() {
  timelineInfo_ = timeline_.info();
  ++timelineVersion_;
}

template <class Optimizer, class Snapshot>
void OptimizationWorker<Optimizer, Snapshot>::showFrameOnce(std::uint64_t id, std::uint64_t generation) {
  const auto* frame = timeline_.find(id);
  if (!frame)
    return;
  const bool newest = frame == &timeline_.back();
  std::shared_ptr<Snapshot> snapshot;
  if (newest) {
    snapshot = build(lastRecord_, nullptr); // the run's own state
  } else {
    const auto mesh = timeline_.restore(*frame);
    snapshot = build(*mesh, frame->mark.iteration, frame->mark.energy, frame->shown, &frame->step,
                     frame->last, frame->mark.verticesDone);
  }
  if (!snapshot)
    return;
  viewed_ = newest ? std::nullopt : std::optional<std::uint64_t>(frame->mark.id);
  {
    std::lock_guard lock(mutex_);
    if (generation_ != generation)
      return;
    viewingPast_ = !newest;
    shownFrame_ = frame->mark.id;
    ++timelineVersion_;
  }
  publish(std::move(snapshot), generation);
}

template <class Optimizer, class Snapshot>
void OptimizationWorker<Optimizer, Snapshot>::branch(std::uint64_t generation) {
  const auto* frame = timeline_.find(*viewed_);
  viewed_.reset();
  if (!frame)
    return;
  const auto mesh = timeline_.restore(*frame);
  optimizer_ = makeOptimizer(*mesh);
  if (frame->options == options_)
    optimizer_->restoreSchemeState(frame->scheme);
  done_ = frame->mark.iteration;
  lastRecord_ = frame->last;
  pristine_ = false;
  timeline_.truncateAfter(frame->mark.id);
  std::lock_guard lock(mutex_);
  if (generation_ != generation)
    return;
  if (history_.size() > static_cast<std::size_t>(done_))
    history_.resize(static_cast<std::size_t>(done_));
  iteration_ = done_;
  energy_ = optimizer_->energy();
  converged_ = optimizer_->converged();
  stopReason_ = converged_ ? stopReasonText(optimizer_->stopReason()) : "";
  viewingPast_ = false;
  timelineChangedLocked();
}

} // namespace vdt
