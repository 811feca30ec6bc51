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
  const float fieldW = -buttonW - ImGui::GetStyle().ItemSpacing.x;
  ImGui::SetNextItemWidth(fieldW);
  ImGui::InputText("##meshpath", &state.meshPath);
  if (meshTooltip)
    itemTooltip(meshTooltip);
  ImGui::SameLine();
  ImGui::BeginDisabled(state.meshPath.empty());
  r.mesh = ImGui::Button("Export mesh", ImVec2(buttonW, 0.0f));
  ImGui::EndDisabled();

  ImGui::SetNextItemWidth(fieldW);
  ImGui::InputText("##historypath", &state.historyPath);
  if (historyTooltip)
    itemTooltip(historyTooltip);
  ImGui::SameLine();
  ImGui::BeginDisabled(state.historyPath.empty());
  r.history = ImGui::Button("Export history", ImVec2(buttonW, 0.0f));
  ImGui::EndDisabled();
  return r;
}

void drawExportPanel(ExportPanelState& state, UiCommands2& out) {
  const ExportRequests r =
      drawExportControls(state, "The format follows the extension: .off .obj .ply",
                         "iteration,energy,max_displacement,flips,seconds (as history.csv of vdt optimize)");
  pushExportCommands(r, state, out);
}

} // namespace vdt::ui
