#include "ui/widgets/panel_layout.h"

#include <algorithm>

namespace vdt::ui {

PanelLayout defaultLayout(ImVec2 d) {
  // At 1280×800: 307 | 666 | 307 wide, plots 272 high, the mesh 666×528.
  const float left = std::clamp(0.24f * d.x, 280.0f, 360.0f);
  const float right = std::clamp(0.24f * d.x, 280.0f, 360.0f);
  const float bottom = std::clamp(0.34f * d.y, 220.0f, 320.0f);
  PanelLayout l;
  l.controls = {ImVec2(0.0f, 0.0f), ImVec2(left, d.y)};
  l.details = {ImVec2(std::max(left, d.x - right), 0.0f), ImVec2(d.x, std::max(0.0f, d.y - bottom))};
  l.plots = {ImVec2(left, std::max(0.0f, d.y - bottom)), ImVec2(std::max(left, d.x), d.y)};
  l.mesh = {ImVec2(left, 0.0f), ImVec2(l.details.min.x, l.plots.min.y)};
  return l;
}

bool updateLayout(PanelLayout& layout, ImVec2& displaySize) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  if (display.x == displaySize.x && display.y == displaySize.y)
    return false;
  layout = defaultLayout(display);
  displaySize = display;
  return true;
}

void placeWindow(const PanelRect& r, bool force) {
  const ImGuiCond cond = force ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  ImGui::SetNextWindowPos(r.min, cond);
  ImGui::SetNextWindowSize(ImVec2(r.max.x - r.min.x, r.max.y - r.min.y), cond);
}

} // namespace vdt::ui
