#include "ui/panels/panel_inspector2.h"

#include "ui/panels/snapshot_metrics2.h"
#include "ui/widgets/panel_common.h"

#include <algorithm>

namespace vdt::ui {

void drawInspectorPanel2(const Snapshot2* s, ViewSettings2& view) {
  const int count = s ? int(s->triangles.size()) : 0;
  ImGui::SetNextItemWidth(ImGui::CalcTextSize("0000000").x + 2.0f * ImGui::GetFrameHeight());
  if (ImGui::InputInt("triangle", &view.selectedTriangle))
    view.selectedTriangle = std::clamp(view.selectedTriangle, -1, count - 1);
  itemTooltip("Click a triangle in the view, or type its index (-1: none).");
  ImGui::SameLine();
  ImGui::Checkbox("gradient arrows", &view.showGradients);

  const TriangleInspection t = s ? inspectTriangle(*s, view.selectedTriangle) : TriangleInspection{};
  if (!t.valid) {
    ImGui::TextDisabled("no triangle selected");
    return;
  }
  // Two narrow tables rather than one wide one: the panel is a side column.
  const ImGuiTableFlags flags =
      ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingFixedFit;
  if (ImGui::BeginTable("##angles", 3, flags)) {
    ImGui::TableSetupColumn("vertex");
    ImGui::TableSetupColumn("angle (deg)");
    ImGui::TableSetupColumn("Lambda(angle)");
    ImGui::TableHeadersRow();
    for (std::size_t i = 0; i < 3; ++i) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::Text("%u%s", t.vertices[i], t.fixed[i] ? " fixed" : "");
      ImGui::TableSetColumnIndex(1);
      ImGui::Text("%.4f", t.anglesDeg[i]);
      ImGui::TableSetColumnIndex(2);
      ImGui::Text("%.8f", t.lambda[i]);
    }
    ImGui::EndTable();
  }
  if (ImGui::BeginTable("##positions", 3, flags)) {
    ImGui::TableSetupColumn("vertex");
    ImGui::TableSetupColumn("x, y");
    ImGui::TableSetupColumn("dE/dv");
    ImGui::TableHeadersRow();
    for (std::size_t i = 0; i < 3; ++i) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::Text("%u", t.vertices[i]);
      ImGui::TableSetColumnIndex(1);
      ImGui::Text("%.5g, %.5g", t.positions[i].x, t.positions[i].y);
      ImGui::TableSetColumnIndex(2);
      ImGui::Text("%.3g, %.3g", t.gradient[i].x, t.gradient[i].y);
    }
    ImGui::EndTable();
  }
  ImGui::Text("energy %.10f   ratio %.6f", t.energy, t.energyRatio);
  itemTooltip("Lambda(a) + Lambda(b) + Lambda(c); the ratio is to 3 Lambda(pi/3), the equilateral triangle.");
}

} // namespace vdt::ui
