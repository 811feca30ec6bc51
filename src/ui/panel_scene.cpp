#include "panel_scene.h"

#include <imgui_stdlib.h>

#include <algorithm>
#include <array>

namespace vdt::ui {

namespace {
// The 2D domains of SPEC §2 (scenes.h).
constexpr std::array<const char*, 3> kDomains{"disk", "disk-ring", "square"};
constexpr std::array<const char*, 3> kColourBy{"energy ratio", "min angle", "radius ratio 2r/R"};
} // namespace

void drawScenePanel(ScenePanelState& state, ViewSettings& view, UiCommands& out) {
  const float labelW = ImGui::CalcTextSize("colour by").x + ImGui::GetStyle().ItemInnerSpacing.x;
  int domain = 0;
  for (std::size_t i = 0; i < kDomains.size(); ++i)
    if (state.spec.domain == kDomains[i])
      domain = int(i);
  ImGui::SetNextItemWidth(-labelW);
  if (ImGui::Combo("domain", &domain, kDomains.data(), int(kDomains.size())))
    state.spec.domain = kDomains[std::size_t(domain)];

  int n = int(std::min<std::size_t>(state.spec.n, 100'000'000));
  ImGui::SetNextItemWidth(-labelW);
  if (ImGui::InputInt("N", &n, 100, 1000))
    state.spec.n = std::size_t(std::clamp(n, 3, 100'000'000));
  itemTooltip("Number of random points.");

  ImGui::SetNextItemWidth(-labelW);
  const std::uint64_t one = 1;
  ImGui::InputScalar("seed", ImGuiDataType_U64, &state.spec.seed, &one);

  if (ImGui::Button("Regenerate", ImVec2(-1.0f, 0.0f)))
    out.push(Regenerate{state.spec});
  state.regenerateRect = lastItemRect();

  const float loadW = ImGui::CalcTextSize("Load").x + 2.0f * ImGui::GetStyle().FramePadding.x;
  ImGui::SetNextItemWidth(-loadW - ImGui::GetStyle().ItemSpacing.x);
  const bool enter = ImGui::InputTextWithHint("##path", "mesh or points file", &state.path,
                                              ImGuiInputTextFlags_EnterReturnsTrue);
  state.pathRect = lastItemRect();
  itemTooltip(
      ".off .obj .ply meshes (re-triangulated), .xyz .txt .node points; or drop a file on the window.");
  ImGui::SameLine();
  ImGui::BeginDisabled(state.path.empty());
  if ((ImGui::Button("Load") || enter) && !state.path.empty())
    out.push(LoadFile{state.path});
  state.loadRect = lastItemRect();
  ImGui::EndDisabled();

  ImGui::Separator();
  int colour = int(view.colourBy);
  ImGui::SetNextItemWidth(-labelW);
  if (ImGui::Combo("colour by", &colour, kColourBy.data(), int(kColourBy.size())))
    view.colourBy = ColourBy(colour);
  ImGui::Checkbox("edges", &view.showEdges);
  ImGui::SameLine();
  ImGui::Checkbox("fixed vertices", &view.showFixed);
  ImGui::Checkbox("flipped edges", &view.showFlipped);
  itemTooltip("Highlight the edges flipped in the last iteration.");
  ImGui::SameLine();
  ImGui::Checkbox("legend", &view.showLegend);
  if (ImGui::Button("Fit view (F)"))
    out.push(FitView{});
}

} // namespace vdt::ui
