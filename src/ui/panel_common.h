#pragma once
// Small helpers shared by the panels.
#include <imgui.h>

namespace vdt::ui {

// Screen rectangle of a widget as last drawn: lets a test (or a tutorial
// overlay) find a button without knowing ImGui's ID stack.
struct ItemRect {
  ImVec2 min{0.0f, 0.0f}, max{0.0f, 0.0f};
  ImVec2 centre() const { return ImVec2(0.5f * (min.x + max.x), 0.5f * (min.y + max.y)); }
  bool empty() const { return !(max.x > min.x && max.y > min.y); }
};

inline ItemRect lastItemRect() {
  return {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
}

// The frame of the labelled widget just drawn, without its label: where a
// slider's value runs from one end to the other.
inline ItemRect lastFrameRect(const char* label) {
  ItemRect r = lastItemRect();
  const float text = ImGui::CalcTextSize(label, nullptr, true).x;
  if (text > 0.0f)
    r.max.x -= text + ImGui::GetStyle().ItemInnerSpacing.x;
  return r;
}

// A hover explanation for the widget just drawn.
inline void itemTooltip(const char* text) {
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s", text);
}

// One "label | value" row of a two-column table; the caller formats value.
inline void tableRow(const char* label, const char* value) {
  ImGui::TableNextRow();
  ImGui::TableSetColumnIndex(0);
  ImGui::TextUnformatted(label);
  ImGui::TableSetColumnIndex(1);
  ImGui::TextUnformatted(value);
}

inline const ImVec4 kErrorColour{1.0f, 0.35f, 0.30f, 1.0f};

} // namespace vdt::ui
