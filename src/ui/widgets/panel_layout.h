#pragma once
// Where the panel windows go: the default arrangement of the 2D and the 3D
// visualiser alike, and its re-application when the window's size changes.
#include <imgui.h>

namespace vdt::ui {

struct PanelRect {
  ImVec2 min{0.0f, 0.0f}, max{0.0f, 0.0f};
};

// The default arrangement for a window of `display` pixels: controls on the
// left, statistics and the inspector on the right, plots along the bottom,
// the mesh in what is left (`mesh`), where the app frames its view.
struct PanelLayout {
  PanelRect controls, details, plots, mesh;
};
// `uiScale` widens the panels with the font (lecture mode); with `hidden`
// the panels are away and the mesh has the whole window.
PanelLayout defaultLayout(ImVec2 display, float uiScale = 1.0f, bool hidden = false);

// What a layout was made for; a change of any of it makes a new one.
struct LayoutKey {
  ImVec2 display{0.0f, 0.0f};
  float uiScale = 1.0f;
  bool hidden = false;
};

// Recomputes `layout` when ImGui's display size, the UI scale or the
// panels' visibility differ from `made` (what it was made for); true then,
// and the windows move back to it.
bool updateLayout(PanelLayout& layout, LayoutKey& made, float uiScale, bool hidden);

// The next window at r: always when `force`, else only on first use (the
// user may move it).
void placeWindow(const PanelRect& r, bool force);

} // namespace vdt::ui
