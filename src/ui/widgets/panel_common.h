#pragma once
// Small helpers shared by the panels.
#include "ui/widgets/measure_glossary.h"
#include <imgui.h>

#include <cstdio>
#include <string>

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

// Keeps the next widget, `width` wide, on the row just drawn when the panel
// has room for it there, else puts it on a row of its own: a row of buttons
// that fits the default window need not be clipped at a narrower one.
inline void sameLineIfFits(float width) {
  ImGui::SameLine();
  if (ImGui::GetContentRegionAvail().x < width)
    ImGui::NewLine();
}

// The width of a button (or checkbox text) labelled `label`, frame included.
inline float buttonWidth(const char* label) {
  return ImGui::CalcTextSize(label, nullptr, true).x + 2.0f * ImGui::GetStyle().FramePadding.x;
}

// A tooltip now, wrapped at 35 characters' width so that a sentence reads
// as a paragraph.
inline void showTooltip(const char* text) {
  ImGui::BeginTooltip();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 35.0f);
  ImGui::TextUnformatted(text);
  ImGui::PopTextWrapPos();
  ImGui::EndTooltip();
}

// A hover explanation for the widget just drawn.
inline void itemTooltip(const char* text) {
  if (ImGui::IsItemHovered())
    showTooltip(text);
}

// One "label | value" row of a two-column table; the caller formats value.
// A label with an entry in the measure glossary says what it is when hovered.
inline void tableRow(const char* label, const char* value) {
  ImGui::TableNextRow();
  ImGui::TableSetColumnIndex(0);
  ImGui::TextUnformatted(label);
  const char* tip = measureTip(label);
  if (tip)
    itemTooltip(tip);
  ImGui::TableSetColumnIndex(1);
  ImGui::TextUnformatted(value);
  if (tip)
    itemTooltip(tip);
}

// tableRow with the value formatted as printf formats `fmt`.
template <class... Args> void tableRowf(const char* label, const char* fmt, Args... args) {
  char value[96];
  std::snprintf(value, sizeof value, fmt, args...);
  tableRow(label, value);
}

inline const ImVec4 kErrorColour{1.0f, 0.35f, 0.30f, 1.0f};

// A shortcut's key pressed this frame. IsKeyPressed asserts on an index
// outside KeysDown; -1 means "off".
inline bool keyPressed(int key, bool repeat) {
  return key >= 0 && key < int(IM_ARRAYSIZE(ImGui::GetIO().KeysDown)) && ImGui::IsKeyPressed(key, repeat);
}

// The app's reply to the last command, in the error colour for an error;
// nothing when there is none.
inline void drawMessage(const std::string& message, bool isError) {
  if (message.empty())
    return;
  ImGui::Separator();
  if (isError)
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
  ImGui::TextWrapped("%s", message.c_str());
  if (isError)
    ImGui::PopStyleColor();
}

// The list of shortcuts at the foot of the controls, greyed out.
inline void drawKeysHint(const char* text) {
  ImGui::Separator();
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("%s", text);
  ImGui::PopStyleColor();
}

} // namespace vdt::ui
