#include "ui/panels/panel_inspector.h"

#include <algorithm>

namespace vdt::ui {

void drawInspectorField(const InspectorLabels& labels, int count, int& selected, bool& showGradients,
                        ItemRect* fieldRect) {
  ImGui::SetNextItemWidth(ImGui::CalcTextSize(labels.widestIndex).x + 2.0f * ImGui::GetFrameHeight());
  if (ImGui::InputInt(labels.element, &selected))
    selected = std::clamp(selected, -1, count - 1);
  if (fieldRect)
    *fieldRect = lastFrameRect(labels.element);
  itemTooltip(labels.fieldTooltip);
  ImGui::SameLine();
  ImGui::Checkbox("gradient arrows", &showGradients);
}

void drawElementEnergy(double energy, double ratio, const char* tooltip) {
  ImGui::Text("energy %.10f   ratio %.6f", energy, ratio);
  itemTooltip(tooltip);
}

} // namespace vdt::ui
