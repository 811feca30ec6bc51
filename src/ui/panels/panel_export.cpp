#include "ui/panels/panel_export.h"

#include <imgui_stdlib.h>

namespace vdt::ui {

ExportRequests drawExportControls(ExportPanelState& state, const char* meshTooltip,
                                  const char* historyTooltip) {
  ExportRequests r;
  r.screenshot = ImGui::Button("Screenshot (S)");
  state.screenshotRect = lastItemRect();
  ImGui::SameLine();
  ImGui::Checkbox("include panels", &state.withPanels);
  ImGui::TextUnformatted("size");
  for (int s : {1, 2, 4}) {
    ImGui::SameLine();
    const char* label = s == 1 ? "1x" : s == 2 ? "2x" : "4x";
    ImGui::RadioButton(label, &state.scale, s);
  }

  const float buttonW = ImGui::CalcTextSize("Export history").x + 2.0f * ImGui::GetStyle().FramePadding.x;
  // A path field and its button, which an empty path disables.
  auto pathRow = [&](const char* id, std::string& path, const char* tooltip, const char* button) {
    ImGui::SetNextItemWidth(-buttonW - ImGui::GetStyle().ItemSpacing.x);
    ImGui::InputText(id, &path);
    if (tooltip)
      itemTooltip(tooltip);
    ImGui::SameLine();
    ImGui::BeginDisabled(path.empty());
    const bool clicked = ImGui::Button(button, ImVec2(buttonW, 0.0f));
    ImGui::EndDisabled();
    return clicked;
  };
  r.mesh = pathRow("##meshpath", state.meshPath, meshTooltip, "Export mesh");
  r.history = pathRow("##historypath", state.historyPath, historyTooltip, "Export history");
  return r;
}

} // namespace vdt::ui
