#pragma once
// The part of a visualiser that follows its optimisation worker, the same
// for OptimizationWorker2 and OptimizationWorker3: this frame's snapshot,
// status and history, and the panels' play / pause / step / reset. With the
// split view on, a second worker (split_run.h) runs another energy on the
// same scene; the run commands and the timeline drive both (the second
// shows the first's iteration), vertex steps and drags the first alone.
#include "app/gui/split_run.h"
#include "app/gui/window_session.h"
#include "core/base/atomic_file.h"
#include "optim/scheme/run_history.h"
#include "optim/scheme/scheme.h"
#include "render/draw/screen_text.h"
#include "ui/panels/ui_commands.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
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
    o.energy = parseEnergy(options.energy);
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
    if (split_)
      split_->fetch();
    if (perFrame_ > 0) {
      const bool first = !status_.converged && status_.hasScene && status_.error.empty();
      const bool second = split_ && split_->runnable();
      if (!first && !second) {
        perFrame_ = 0;
      } else {
        if (first && status_.idle)
          worker_.step(perFrame_);
        if (second && split_->status.idle)
          split_->worker.step(perFrame_);
        status_.playing = true; // the panels show Pause for a paced run too
      }
    }
  }

  // The split view: a second worker runs `energy` on the scene loaded last,
  // brought to the first's iteration and playing if it plays.
  void startSplit(Energy energy) {
    if (split_ && split_->energy == energy)
      return;
    split_.reset(); // the old one's thread joins first
    if (!scene_)
      return;
    split_ = std::make_unique<SplitRun<Worker>>(energy, worker_.options(), scene_);
    const WorkerStatus s = worker_.status();
    if (s.iteration > 0)
      split_->worker.step(s.iteration);
    if (s.playing)
      split_->worker.play();
  }
  void stopSplit() { split_.reset(); }

public:
  // The first run's energy, and the split view's second (none: no split view).
  Energy energy() const { return worker_.options().energy; }
  std::optional<Energy> splitEnergy() const {
    return split_ ? std::optional<Energy>(split_->energy) : std::nullopt;
  }

protected:
  int meshPanes() const override { return split_ ? 2 : 1; }
  // The energy of the run drawn in `pane` (0: the first's).
  Energy paneEnergy(int pane) const {
    return pane == 1 && split_ ? split_->energy : worker_.options().energy;
  }
  // The newest snapshot of the run drawn in `pane`.
  const auto& paneSnapshot(int pane) const { return pane == 1 && split_ ? split_->snapshot : snapshot_; }
  // The panels' view of the second run (null without a split view); `in`
  // holds it for the frame.
  template <class SplitInputs> const SplitInputs* splitInputs(SplitInputs& in) const {
    if (!split_)
      return nullptr;
    in.snapshot = split_->snapshot;
    in.status = split_->status;
    in.history = split_->history;
    in.first = worker_.options().energy;
    in.energy = split_->energy;
    return &in;
  }

  // A new scene for the first worker and the second: one copy for both,
  // kept for a split view turned on later. The old scene goes first: two
  // large scenes need not be in memory together.
  void loadWorkers(typename Worker::Mesh&& mesh) {
    scene_.reset();
    scene_ = std::make_shared<const typename Worker::Mesh>(std::move(mesh));
    if (split_)
      split_->worker.load(scene_);
    worker_.load(scene_);
  }
  void setWorkerOptions(const typename Worker::Options& options) {
    worker_.setOptions(options);
    if (split_)
      split_->setOptions(options);
  }

  // The picture's title: what changes from frame to frame (the panels list
  // the counts); empty, the renderer's own, before the first scene.
  // In the split view each half's title starts with its run's energy, and
  // both give E with fewer digits, or not at all, where the full line of
  // either would not fit in `width` pixels of text at `textScale` (a half
  // is narrow): the two titles always read alike.
  std::string frameTitle(int pane = 0, float width = 0.0f, float textScale = 1.0f) const {
    if (!paneSnapshot(pane))
      return {};
    if (!split_)
      return paneTitle(pane, 6);
    int digits = 6;
    for (int d : {6, 2, -1}) {
      digits = d;
      bool fits = true;
      for (int p = 0; p < meshPanes(); ++p)
        fits = fits && (width <= 0.0f || render::textWidth(paneTitle(p, d), textScale) <= width);
      if (fits)
        break;
    }
    return paneTitle(pane, digits);
  }
  // One pane's title with E to `digits` decimals (< 0: without E).
  std::string paneTitle(int pane, int digits) const {
    const auto& snapshot = paneSnapshot(pane);
    if (!snapshot)
      return {};
    char title[128];
    const char* energy = split_ ? energyName(paneEnergy(pane)) : "";
    const char* gap = split_ ? "   " : "";
    if (digits >= 0)
      std::snprintf(title, sizeof title, "%s%siteration %d   E = %.*f", energy, gap, snapshot->iteration,
                    digits, snapshot->energy);
    else
      std::snprintf(title, sizeof title, "%s%siteration %d", energy, gap, snapshot->iteration);
    return title;
  }

  // Nothing will change without input: the worker has nothing to do and its
  // newest snapshot is the one shown (checked in that order: an idle worker
  // publishes nothing more).
  // A paced run is never idle: it hands the worker its next steps each frame.
  bool idle() const override {
    return perFrame_ == 0 && worker_.status().idle && worker_.latest() == snapshot_ &&
           (!split_ || split_->idle());
  }
  // Both runs of a split view.
  bool showsFinishedIteration(int iteration) override {
    const bool second = !split_ || split_->showsFinished(iteration);
    return vdt::showsFinishedIteration(
               worker_, snapshot_, [this] { return idle(); }, iteration) &&
           second;
  }
  std::chrono::steady_clock::time_point shownPublished() const override {
    return snapshot_ ? snapshot_->published : std::chrono::steady_clock::time_point{};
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
    if (split_ && split_->snapshot) {
      std::snprintf(energy, sizeof energy, "%.9g", split_->snapshot->energy);
      s += std::string("; beside it ") + energyName(split_->energy) + " at iteration " +
           std::to_string(split_->snapshot->iteration) + ", energy " + energy;
    }
    return s;
  }
  bool hasMesh() const override { return snapshot_ != nullptr; }

  // A derived viewer adds its own with `using WorkerSession::applyOne;`.
  void applyOne(const ui::Play& p) {
    perFrame_ = p.perFrame;
    if (perFrame_ == 0) {
      worker_.play();
      if (split_)
        split_->worker.play();
    }
  }
  void applyOne(const ui::SetPace& p) {
    const bool running = perFrame_ > 0 || status_.playing;
    if (!running)
      return;
    // A free run stops after the iteration in flight; a paced one goes on
    // from the next frame.
    worker_.pause();
    if (split_)
      split_->worker.pause();
    applyOne(ui::Play{p.perFrame});
  }
  void applyOne(const ui::Pause&) {
    perFrame_ = 0;
    worker_.pause();
    if (split_)
      split_->worker.pause();
  }
  void applyOne(const ui::Step& s) {
    perFrame_ = 0;
    worker_.step(s.n);
    if (split_)
      split_->worker.step(s.n);
  }
  void applyOne(const ui::Reset&) {
    perFrame_ = 0;
    worker_.reset();
    if (split_)
      split_->worker.reset();
  }
  // The timeline is the first run's; the split view's second run shows its
  // own state of the same iteration (the newest whole iteration at or before
  // it that its timeline kept), so both halves show the same moment.
  void applyOne(const ui::ShowFrame& f) {
    perFrame_ = 0;
    worker_.showFrame(f.id);
    if (!split_)
      return;
    const auto shown = std::find_if(timeline_.frames.begin(), timeline_.frames.end(),
                                    [&](const TimelineMark& m) { return m.id == f.id; });
    if (shown == timeline_.frames.end())
      return;
    const TimelineInfo second = split_->worker.timeline();
    const TimelineMark* same = nullptr;
    for (const TimelineMark& m : second.frames)
      if (m.iteration <= shown->iteration && m.verticesDone == 0 && !m.drag)
        same = &m;
    if (same)
      split_->worker.showFrame(same->id);
  }
  void applyOne(const ui::ResumeHere&) {
    worker_.resumeHere();
    if (split_)
      split_->worker.resumeHere();
  }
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
  std::unique_ptr<SplitRun<Worker>> split_; // the split view's second run, if on
  // The scene loaded last: both workers' iteration 0 (shared, not copied),
  // and a split view turned on later starts from it.
  std::shared_ptr<const typename Worker::Mesh> scene_;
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
  end.energy = energyName(view.energy());
  end.split = view.splitEnergy() ? energyName(*view.splitEnergy()) : "";
  return end;
}

} // namespace vdt
