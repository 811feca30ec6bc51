#pragma once
// The scene: a built-in point set (the dimension, domain, N and seed) or a
// file. Each dimension gives its choices (panels2.cpp, panels3.cpp).
#include "core/points/scenes.h"
#include "ui/panels/ui_commands.h"
#include "ui/widgets/panel_common.h"

#include <span>
#include <string>

namespace vdt::ui {

struct ScenePanelState {
  SceneSpec spec;   // the app may set it to the scene it started with
  std::string path; // file to load
  // What is shown now, set by the app at each load: the file's name or the
  // built-in scene's description, and whether it is a file's mesh taken as
  // it is (its boundary kept).
  std::string current;
  bool domain = false;
  ItemRect regenerateRect, pathRect, loadRect, otherDimensionRect;
};

// What a built-in scene may be: its domains (the combo's entries) and the
// point counts allowed; and what may be loaded.
struct SceneChoices {
  std::span<const char* const> domains;
  const char* domainTooltip; // null: none
  int minN, maxN;
  const char* nTooltip;
  int dimension;                    // 2 or 3: the window's
  const char* otherDimensionDomain; // the domain a switch to the other dimension starts with
  const char* loadHint;             // in the empty path field
  const char* loadTooltip;          // the file formats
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

// Both, into the current window, sending Regenerate or LoadFile.
// "showing ..." for state.current, below the scene's controls (which keep
// their place whatever the name's length).
void drawCurrentScene(const ScenePanelState& state);

template <class Commands>
void drawScenePanel(ScenePanelState& state, const SceneChoices& choices, float labelW, Commands& out) {
  if (drawSceneSpec(state.spec, choices, labelW, state.regenerateRect, state.otherDimensionRect))
    out.push(Regenerate{state.spec});
  if (drawLoadRow(state.path, choices.loadHint, choices.loadTooltip, state.pathRect, state.loadRect))
    out.push(LoadFile{state.path});
  drawCurrentScene(state);
}

} // namespace vdt::ui
