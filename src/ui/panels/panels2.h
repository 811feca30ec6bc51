#pragma once
// All panels in their default arrangement, and the keyboard shortcuts.
//
// Each frame, between ImGui::NewFrame() and ImGui::Render(), the app calls
//   PanelInputs2 in{worker.latest(), worker.status(), history, message, isError};
//   ui::UiCommands2 commands;
//   ui::drawPanels2(in, panelState, commands);
// and then applies commands.list in order and reads panelState.view.
#include "optim/worker/snapshot2.h"
#include "optim/worker/worker2.h"
#include "ui/panels/panel_energy.h"
#include "ui/panels/panel_export.h"
#include "ui/panels/panel_histograms2.h"
#include "ui/panels/panel_optimiser.h"
#include "ui/panels/panel_scene.h"
#include "ui/panels/run_history_view.h"
#include "ui/panels/ui_commands.h"
#include "ui/widgets/panel_layout.h"

#include <span>
#include <string>

namespace vdt::ui {

struct PanelInputs2 {
  SnapshotPtr2 snapshot;               // the newest one; null before the first scene
  WorkerStatus status;                 // taken in the same frame
  std::span<const HistoryRow> history; // the worker's history, iteration 1 first
  // The app's reply to the last command (file written, load failed, ...).
  std::string message;
  bool messageIsError = false;
};

struct PanelState2 {
  OptimiserPanelState2 optimiser;
  ScenePanelState2 scene;
  ExportPanelState exporting;
  EnergyPanelState2 energy;
  HistogramPanelState histograms;
  ViewSettings2 view;
  KeyMap keys;
  RunHistoryView run;

  // Output: the layout of the last frame (the panels move back to it when
  // the window's size changes).
  PanelLayout layout;
  ImVec2 layoutDisplaySize{0.0f, 0.0f};
};

void drawPanels2(const PanelInputs2& in, PanelState2& state, UiCommands2& out);

// The shortcuts of state.keys, unless ImGui wants the keyboard (a text field
// is active). drawPanels2 calls it; separate for apps with their own layout.
void handleShortcuts2(const PanelInputs2& in, PanelState2& state, UiCommands2& out);

} // namespace vdt::ui
