#pragma once
// The part of a visualiser that follows its optimisation worker, the same
// for OptimizationWorker2 and OptimizationWorker3: this frame's snapshot,
// status and history, and the panels' play / pause / step / reset.
#include "ui/ui_commands.h"
#include "window_session.h"

#include <cstdio>
#include <string>
#include <type_traits>
#include <utility>

namespace vdt {

template <class Worker> class WorkerSession : public WindowSession {
protected:
  using WindowSession::WindowSession;

  // The worker's newest state, taken once for the whole frame.
  void fetchWorkerState() {
    snapshot_ = worker_.latest();
    status_ = worker_.status();
    history_ = worker_.history();
  }

  // The picture's title: what changes from frame to frame (the panels list
  // the counts); empty, the renderer's own, before the first scene.
  std::string frameTitle() const {
    if (!snapshot_)
      return {};
    char title[96];
    std::snprintf(title, sizeof title, "iteration %d   E = %.6f", snapshot_->iteration, snapshot_->energy);
    return title;
  }

  bool idle() const override { return worker_.status().idle; }
  bool hasMesh() const override { return snapshot_ != nullptr; }

  // A derived viewer adds its own with `using WorkerSession::applyOne;`.
  void applyOne(const ui::Play&) { worker_.play(); }
  void applyOne(const ui::Pause&) { worker_.pause(); }
  void applyOne(const ui::Step& s) { worker_.step(s.n); }
  void applyOne(const ui::Reset&) { worker_.reset(); }

  Worker worker_;
  std::decay_t<decltype(std::declval<const Worker&>().latest())> snapshot_;
  std::decay_t<decltype(std::declval<const Worker&>().status())> status_;
  std::decay_t<decltype(std::declval<const Worker&>().history())> history_;
};

} // namespace vdt
