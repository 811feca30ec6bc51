#pragma once
// Play/Pause, Step, Reset, the optimiser's options and the worker's state.
#include "optim/worker2d.h"
#include "panel_common.h"
#include "ui_commands.h"

namespace vdt::ui {

struct OptimiserPanelState {
  // The UI's copy of the options: the app sets it once (to what it gave the
  // worker); every change here is sent as SetOptions.
  Optimizer2Options options;
  int stepCount = 1; // iterations per Step click or key press
  ItemRect playPauseRect, stepRect, resetRect, stepVertexRect;
  ItemRect stepSliderRect, tolRect; // the sliders' frames, without their labels
};

// Draws into the current window.
void drawOptimiserPanel(const WorkerStatus2& status, OptimiserPanelState& state, UiCommands& out);

// ε's default when Optimizer2Options::step is 0 (optimizer2d.h).
double defaultStep(Scheme2 scheme);

} // namespace vdt::ui
