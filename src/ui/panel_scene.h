#pragma once
// The scene (built-in point set or a file) and what the view shows.
#include "panel_common.h"
#include "ui_commands.h"

#include <string>

namespace vdt::ui {

struct ScenePanelState {
  SceneSpec spec;   // the app may set it to the scene it started with
  std::string path; // file to load
  ItemRect regenerateRect, pathRect, loadRect;
};

// Draws into the current window.
void drawScenePanel(ScenePanelState& state, ViewSettings& view, UiCommands& out);

} // namespace vdt::ui
