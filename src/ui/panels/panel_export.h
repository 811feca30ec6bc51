#pragma once
// Screenshot, mesh and history export; the app writes the files. Shared with
// the 3D panels, which name other mesh formats.
#include "ui/panels/ui_commands.h"
#include "ui/widgets/panel_common.h"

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
void drawExportPanel(ExportPanelState& state, UiCommands2& out);

// --- Shared pieces ------------------------------------------------------------

struct ExportRequests {
  bool screenshot = false, mesh = false, history = false;
};

// The panel's widgets; the tooltips name the formats (null: none).
ExportRequests drawExportControls(ExportPanelState& state, const char* meshTooltip,
                                  const char* historyTooltip);

template <class Commands>
void pushExportCommands(const ExportRequests& r, const ExportPanelState& state, Commands& out) {
  if (r.screenshot)
    out.push(Screenshot{state.scale, state.withPanels});
  if (r.mesh)
    out.push(ExportMesh{state.meshPath});
  if (r.history)
    out.push(ExportHistory{state.historyPath});
}

} // namespace vdt::ui
