#pragma once
// Play/Pause, Step, Reset, the optimiser's options and the worker's state,
// for the options of either dimension (Optimizer2Options, Optimizer3Options:
// their fields of the same name).
#include "optim/scheme/scheme.h"
#include "optim/worker/optimization_worker.h"
#include "ui/panels/ui_commands.h"
#include "ui/widgets/panel_common.h"

#include <string>

namespace vdt::ui {

template <class Options> struct OptimiserPanelState {
  // The UI's copy of the options: the app sets it once (to what it gave the
  // worker); every change here is sent as SetOptions (sliders on release).
  Options options;
  int stepCount = 1; // iterations per Step click or key press
  int perFrame = 0;  // iterations per frame while playing; 0: as fast as possible
  // The split view: a second run of `splitEnergy` beside this one (the app
  // sets both from the command line; the panel and D change them).
  bool split = false;
  Energy splitEnergy = Energy::Odt;
  ItemRect playPauseRect, stepRect, resetRect, stepVertexRect, schemeRect, perFrameRect;
  ItemRect stepSliderRect, tolRect; // the sliders' frames, without their labels
  ItemRect splitRect;               // the split view's checkbox
};

// Which of Play/Pause, Step and Reset the user asked for this frame, by
// button or by key.
struct RunRequests {
  bool playPause = false, step = false, reset = false;
  bool paceChanged = false; // the iterations-per-frame control moved
};

// The Play/Pause, Step (with its count) and Reset buttons on one line; the
// caller disables them while there is no scene.
RunRequests drawRunButtons(bool playing, bool converged, int& stepCount, int& perFrame,
                           ItemRect& playPauseRect, ItemRect& stepRect, ItemRect& resetRect,
                           ItemRect& perFrameRect);
// The same from the keyboard (Space, N or Right, R).
RunRequests runKeysPressed(const KeyMap& keys);

template <class Commands>
void pushRunCommands(const RunRequests& r, bool playing, int stepCount, int perFrame, Commands& out) {
  if (r.playPause) {
    if (playing)
      out.push(Pause{});
    else
      out.push(Play{perFrame});
  }
  if (r.paceChanged)
    out.push(SetPace{perFrame});
  if (r.step)
    out.push(Step{stepCount});
  if (r.reset)
    out.push(Reset{});
}

// The scheme, step ε and tolerance controls of the options. True when a change is
// to be sent: a scheme change at once, the sliders when released, not while
// dragging (every change rebuilds the optimiser and empties its L-BFGS
// memory).
struct SchemeOptionRects {
  ItemRect* scheme;
  ItemRect* stepSlider;
  ItemRect* tol;
};
// The energy, then (hyperbolic) the scheme and its step, with the thesis
// scheme the ε schedule's checkbox (stepSchedule), and the tolerance.
bool drawSchemeOptions(Energy& energy, Scheme& scheme, double& step, double& tol, bool& stepSchedule,
                       const char* schemeTooltip, const SchemeOptionRects& rects);

// The threads slider (0: all cores). True when a change is to be sent.
bool drawThreadsOption(int& threads);
// The thesis scheme's "Step vertex (V)" button: true when clicked. rect is
// where it was drawn (empty when the scheme is not the thesis').
bool drawStepVertexButton(bool thesis, ItemRect& rect);

const char* phaseName(WorkerPhase p);

// The split view's checkbox and the energy of the run beside: true when
// either changed (to be sent as SetSplit).
bool drawSplitOption(bool& split, Energy& energy, ItemRect& rect);

// The optimiser panel's controls, in their order: run buttons, Step vertex
// (thesis scheme), scheme options and threads. A change of the options is
// sent as SetOptions{state.options}. The caller draws its status lines after
// them.
template <class Options, class Commands>
void drawOptimiserControls(const WorkerStatus& status, OptimiserPanelState<Options>& state, Commands& out,
                           const char* schemeTooltip) {
  ImGui::BeginDisabled(!status.hasScene);
  // Drawn first: the buttons may change stepCount and perFrame this frame.
  const RunRequests run =
      drawRunButtons(status.playing, status.converged && !status.viewingPast, state.stepCount, state.perFrame,
                     state.playPauseRect, state.stepRect, state.resetRect, state.perFrameRect);
  pushRunCommands(run, status.playing, state.stepCount, state.perFrame, out);
  if (drawStepVertexButton(state.options.scheme == Scheme::Thesis, state.stepVertexRect))
    out.push(StepVertex{});
  ImGui::EndDisabled();

  auto& o = state.options;
  bool send = drawSchemeOptions(o.energy, o.scheme, o.step, o.tol, o.stepSchedule, schemeTooltip,
                                {&state.schemeRect, &state.stepSliderRect, &state.tolRect});
  send |= drawThreadsOption(o.threads);
  if (send)
    out.push(SetOptions<Options>{o});
  if (drawSplitOption(state.split, state.splitEnergy, state.splitRect))
    out.push(SetSplit{state.split, state.splitEnergy});
}

// "no scene loaded" and the worker's last error, under the status line.
void drawWorkerProblems(bool hasScene, const std::string& error);

} // namespace vdt::ui
