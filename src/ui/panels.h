#pragma once
// All panels in their default arrangement, and the keyboard shortcuts.
//
// Each frame, between ImGui::NewFrame() and ImGui::Render(), the app calls
//   PanelInputs in{worker.latest(), worker.status(), history, message, isError};
//   ui::UiCommands commands;
//   ui::drawPanels(in, panelState, commands);
// and then applies commands.list in order and reads panelState.view.
#include "core/snapshot2d.h"
#include "optim/worker2d.h"
#include "panel_energy.h"
#include "panel_export.h"
#include "panel_histograms.h"
#include "panel_layout.h"
#include "panel_optimiser.h"
#include "panel_scene.h"
#include "run_history_view.h"
#include "ui_commands.h"

#include <span>
#include <string>

namespace vdt::ui {

struct PanelInputs {
  SnapshotPtr2 snapshot;                      // the newest one; null before the first scene
  WorkerStatus2 status;                       // taken in the same frame
  std::span<const IterationSummary2> history; // the worker's history, iteration 1 first
  // The app's reply to the last command (file written, load failed, ...).
  std::string message;
  bool messageIsError = false;
};

struct PanelState {
  OptimiserPanelState optimiser;
  ScenePanelState scene;
  ExportPanelState exporting;
  EnergyPanelState energy;
  HistogramPanelState histograms;
  ViewSettings view;
  KeyMap keys;
  RunHistoryView run;

  // Output: the layout of the last frame (the panels move back to it when
  // the window's size changes).
  PanelLayout layout;
  ImVec2 layoutDisplaySize{0.0f, 0.0f};
};

void drawPanels(const PanelInputs& in, PanelState& state, UiCommands& out);

// The shortcuts of state.keys, unless ImGui wants the keyboard (a text field
// is active). drawPanels calls it; separate for apps with their own layout.
void handleShortcuts(const PanelInputs& in, PanelState& state, UiCommands& out);

} // namespace vdt::ui
