#include "ui/widgets/panel_layout.h"

#include <algorithm>

namespace vdt::ui {

PanelLayout defaultLayout(ImVec2 d, float uiScale, bool hidden) {
  PanelLayout l;
  if (hidden) {
    l.mesh = {ImVec2(0.0f, 0.0f), d};
    return l;
  }
  // At 1280×800: 307 | 666 | 307 wide, plots 272 high, the mesh 666×528.
  // Scaled up, the panels take at most 40 % of the width and half the height.
  const float left = std::min(std::clamp(0.24f * d.x, 280.0f * uiScale, 360.0f * uiScale), 0.4f * d.x);
  const float right = left;
  const float bottom = std::min(std::clamp(0.34f * d.y, 220.0f * uiScale, 320.0f * uiScale), 0.5f * d.y);
  l.controls = {ImVec2(0.0f, 0.0f), ImVec2(left, d.y)};
  l.details = {ImVec2(std::max(left, d.x - right), 0.0f), ImVec2(d.x, std::max(0.0f, d.y - bottom))};
  l.plots = {ImVec2(left, std::max(0.0f, d.y - bottom)), ImVec2(std::max(left, d.x), d.y)};
  l.mesh = {ImVec2(left, 0.0f), ImVec2(l.details.min.x, l.plots.min.y)};
  return l;
}

bool updateLayout(PanelLayout& layout, LayoutKey& made, float uiScale, bool hidden) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  if (display.x == made.display.x && display.y == made.display.y && uiScale == made.uiScale &&
      hidden == made.hidden)
    return false;
  layout = defaultLayout(display, uiScale, hidden);
  made = {display, uiScale, hidden};
  return true;
}

void placeWindow(const PanelRect& r, bool force) {
  const ImGuiCond cond = force ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  ImGui::SetNextWindowPos(r.min, cond);
  ImGui::SetNextWindowSize(ImVec2(r.max.x - r.min.x, r.max.y - r.min.y), cond);
}

} // namespace vdt::ui
