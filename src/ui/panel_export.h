#pragma once
// Screenshot, mesh and history export; the app writes the files.
#include "panel_common.h"
#include "ui_commands.h"

#include <string>

namespace vdt::ui {

struct ExportPanelState {
  bool withPanels = true;
  int scale = 1; // 1, 2 or 4
  std::string meshPath = "vdt_mesh.off";
  std::string historyPath = "vdt_history.csv";
  ItemRect screenshotRect;
};

// Draws into the current window.
void drawExportPanel(ExportPanelState& state, UiCommands& out);

} // namespace vdt::ui
