#pragma once
// The scene (built-in point set or a file) and what the view shows. The
// scene and file rows are shared with the 3D panels.
#include "ui/panels/ui_commands.h"
#include "ui/widgets/panel_common.h"

#include <span>
#include <string>

namespace vdt::ui {

struct ScenePanelState2 {
  SceneSpec spec;   // the app may set it to the scene it started with
  std::string path; // file to load
  ItemRect regenerateRect, pathRect, loadRect, otherDimensionRect;
};

// Draws into the current window.
void drawScenePanel2(ScenePanelState2& state, ViewSettings2& view, UiCommands2& out);

// --- Shared pieces ------------------------------------------------------------

// What a built-in scene may be: its domains (the combo's entries) and the
// point counts allowed.
struct SceneChoices {
  std::span<const char* const> domains;
  const char* domainTooltip; // null: none
  int minN, maxN;
  const char* nTooltip;
  int dimension;                    // 2 or 3: the window's
  const char* otherDimensionDomain; // the domain a switch to the other dimension starts with
};

// The dimension (2D / 3D), domain, N and seed, then Regenerate, fields
// `labelW` short of the window's width for their labels. True when a scene
// is to be generated from spec: Regenerate pressed, or the other dimension
// chosen (spec.domain is then choices.otherDimensionDomain, and the app opens
// that dimension's view). otherDimensionRect: where that choice was drawn.
bool drawSceneSpec(SceneSpec& spec, const SceneChoices& choices, float labelW, ItemRect& regenerateRect,
                   ItemRect& otherDimensionRect);

// The path field and Load; true when Load was pressed or Enter hit in the
// field, with a path.
bool drawLoadRow(std::string& path, const char* hint, const char* tooltip, ItemRect& pathRect,
                 ItemRect& loadRect);

} // namespace vdt::ui
