#pragma once
// Screenshot, mesh and history export; the app writes the files. Each
// dimension names its mesh formats.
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

struct ExportRequests {
  bool screenshot = false, mesh = false, history = false;
};

// The panel's widgets, into the current window; the tooltips name the
// formats (null: none).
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
