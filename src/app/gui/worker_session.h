#pragma once
// The part of a visualiser that follows its optimisation worker, the same
// for OptimizationWorker2 and OptimizationWorker3: this frame's snapshot,
// status and history, and the panels' play / pause / step / reset.
#include "app/gui/window_session.h"
#include "core/base/atomic_file.h"
#include "optim/scheme/run_history.h"
#include "optim/scheme/scheme.h"
#include "ui/panels/ui_commands.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>
#include <utility>

namespace vdt {

template <class Worker> class WorkerSession : public WindowSession {
protected:
  // The worker starts with the scheme and step the command line asked for
  // (the derived view copies worker_.options() into its panel).
  WorkerSession(GLFWwindow* window, const ViewerOptions& options) : WindowSession(window, options) {
    auto o = worker_.options();
    o.scheme = parseScheme(options.scheme);
    o.step = options.step;
    o.stepSchedule = options.stepSchedule;
    worker_.setOptions(o);
  }

  // The worker's newest state, taken once for the whole frame. A paced run
  // (Play with perFrame K) is driven from here: each frame that finds the
  // worker idle hands it the next K iterations, so the window shows them all.
  void fetchWorkerState() {
    snapshot_ = worker_.latest();
    status_ = worker_.status();
    history_ = worker_.history();
    if (status_.timelineVersion != timelineVersion_) {
      timeline_ = worker_.timeline();
      timelineVersion_ = status_.timelineVersion;
    }
    if (perFrame_ > 0) {
      if (status_.converged || !status_.hasScene || !status_.error.empty()) {
        perFrame_ = 0;
      } else {
        if (status_.idle)
          worker_.step(perFrame_);
        status_.playing = true; // the panels show Pause for a paced run too
      }
    }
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

  // Nothing will change without input: the worker has nothing to do and its
  // newest snapshot is the one shown (checked in that order: an idle worker
  // publishes nothing more).
  // A paced run is never idle: it hands the worker its next steps each frame.
  bool idle() const override {
    return perFrame_ == 0 && worker_.status().idle && worker_.latest() == snapshot_;
  }
  bool showsFinishedIteration(int iteration) override {
    const WorkerStatus s = worker_.status();
    if (s.converged && s.stepsLeft > 0)
      worker_.pause(); // the steps left would change nothing
    return idle() && snapshot_ && s.stepsLeft == 0 &&
           (snapshot_->iteration == iteration || (s.converged && snapshot_->iteration == s.iteration));
  }
  // What a script needs to check a window run: the iteration shown, the
  // vertex steps taken into the next one, and the energy shown.
  std::string shownState() const override {
    if (!snapshot_)
      return "no scene";
    char energy[64];
    std::snprintf(energy, sizeof energy, "%.9g", snapshot_->energy);
    std::string s = "iteration " + std::to_string(snapshot_->iteration);
    if (snapshot_->verticesDone > 0)
      s += ", " + std::to_string(snapshot_->verticesDone) + " vertex steps into iteration " +
           std::to_string(snapshot_->iteration + 1);
    s += ", energy ";
    s += energy;
    if (status_.viewingPast)
      s += " (a past state: the run is at iteration " + std::to_string(status_.iteration) + ")";
    // Steps asked for and not yet shown (a slow machine is behind the keys):
    // done but not yet on show, the one in flight, and those queued.
    const WorkerStatus now = worker_.status();
    const bool inFlight = now.phase == WorkerPhase::Iterating || now.phase == WorkerPhase::Publishing;
    const int owed = (now.iteration - snapshot_->iteration) + now.stepsLeft + (inFlight ? 1 : 0);
    if (owed > 0 && !now.playing && !now.viewingPast && perFrame_ == 0)
      s += ", " + std::to_string(owed) + (owed == 1 ? " step" : " steps") + " still to run";
    return s;
  }
  bool hasMesh() const override { return snapshot_ != nullptr; }

  // A derived viewer adds its own with `using WorkerSession::applyOne;`.
  void applyOne(const ui::Play& p) {
    perFrame_ = p.perFrame;
    if (perFrame_ == 0)
      worker_.play();
  }
  void applyOne(const ui::SetPace& p) {
    const bool running = perFrame_ > 0 || status_.playing;
    if (!running)
      return;
    worker_
        .pause(); // a free run stops after the iteration in flight; a paced one goes on from the next frame
    applyOne(ui::Play{p.perFrame});
  }
  void applyOne(const ui::Pause&) {
    perFrame_ = 0;
    worker_.pause();
  }
  void applyOne(const ui::Step& s) {
    perFrame_ = 0;
    worker_.step(s.n);
  }
  void applyOne(const ui::Reset&) {
    perFrame_ = 0;
    worker_.reset();
  }
  void applyOne(const ui::ShowFrame& f) {
    perFrame_ = 0;
    worker_.showFrame(f.id);
  }
  void applyOne(const ui::ResumeHere&) { worker_.resumeHere(); }
  // The columns of `vdt optimize`'s history.csv, from this frame's history.
  void applyOne(const ui::ExportHistory& e) {
    // The displacements in the input's units (scene_input.h: a scene outside
    // [2^-100, 2^100] runs scaled by 2^scaleExponent_).
    auto rows = history_;
    for (auto& row : rows)
      row.maxDisplacement = std::ldexp(row.maxDisplacement, -scaleExponent_);
    writeTextAtomically(e.path, historyCsv(status_.initial, rows));
    saySaved("history", e.path);
  }
  // Loading another scene ends a paced run, as it ends a free one.
  void stopPacing() { perFrame_ = 0; }

  Worker worker_;
  int perFrame_ = 0; // > 0: a paced run, this many iterations per frame
  std::decay_t<decltype(std::declval<const Worker&>().latest())> snapshot_;
  std::decay_t<decltype(std::declval<const Worker&>().status())> status_;
  std::decay_t<decltype(std::declval<const Worker&>().history())> history_;
  TimelineInfo timeline_; // refreshed when the worker's timeline changes
  int scaleExponent_ = 0; // the scene's positions are the input's times 2^scaleExponent_
  std::uint64_t timelineVersion_ = ~std::uint64_t(0);
};

// One view's session in the open window, for viewer.h's runViewer, which
// goes on with the other view when this one asks for it (switchTo).
template <class View> ViewEnd runSession(GLFWwindow* window, const ViewerOptions& options) {
  View view(window, options);
  view.loadInitialScene();
  ViewEnd end;
  end.code = view.run();
  end.frames = view.framesDrawn();
  end.next = view.takeNextScene();
  return end;
}

} // namespace vdt
