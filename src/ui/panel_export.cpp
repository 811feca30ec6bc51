#include "panel_export.h"

#include <imgui_stdlib.h>

namespace vdt::ui {

void drawExportPanel(ExportPanelState& state, UiCommands& out) {
  if (ImGui::Button("Screenshot (S)"))
    out.push(Screenshot{state.scale, state.withPanels});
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
  itemTooltip("The format follows the extension: .off .obj .ply");
  ImGui::SameLine();
  ImGui::BeginDisabled(state.meshPath.empty());
  if (ImGui::Button("Export mesh", ImVec2(buttonW, 0.0f)))
    out.push(ExportMesh{state.meshPath});
  ImGui::EndDisabled();

  ImGui::SetNextItemWidth(fieldW);
  ImGui::InputText("##historypath", &state.historyPath);
  itemTooltip("iteration,energy,max_displacement,flips,seconds (as history.csv of vdt optimize)");
  ImGui::SameLine();
  ImGui::BeginDisabled(state.historyPath.empty());
  if (ImGui::Button("Export history", ImVec2(buttonW, 0.0f)))
    out.push(ExportHistory{state.historyPath});
  ImGui::EndDisabled();
}

} // namespace vdt::ui
