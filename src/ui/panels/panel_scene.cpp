#include "ui/panels/panel_scene.h"

#include <imgui_stdlib.h>

#include <algorithm>

namespace vdt::ui {

bool drawSceneSpec(SceneSpec& spec, const SceneChoices& choices, float labelW, ItemRect& regenerateRect,
                   ItemRect& otherDimensionRect) {
  // The dimension first: it decides which domains there are.
  bool switched = false;
  for (const int d : {2, 3}) {
    if (d == 3)
      ImGui::SameLine();
    if (ImGui::RadioButton(d == 2 ? "2D" : "3D", choices.dimension == d) && choices.dimension != d) {
      spec.domain = choices.otherDimensionDomain;
      switched = true;
    }
    if (d != choices.dimension)
      otherDimensionRect = lastItemRect();
  }
  ImGui::SameLine();
  ImGui::TextUnformatted("dimension");
  itemTooltip(choices.dimension == 2 ? "3D: a new scene of tetrahedra (cube) in the 3D view"
                                     : "2D: a new scene of triangles (disk-ring) in the 2D view");

  int domain = 0;
  for (std::size_t i = 0; i < choices.domains.size(); ++i)
    if (spec.domain == choices.domains[i])
      domain = int(i);
  ImGui::SetNextItemWidth(-labelW);
  if (ImGui::Combo("domain", &domain, choices.domains.data(), int(choices.domains.size())))
    spec.domain = choices.domains[std::size_t(domain)];
  if (choices.domainTooltip)
    itemTooltip(choices.domainTooltip);

  int n = int(std::min<std::size_t>(spec.n, std::size_t(choices.maxN)));
  ImGui::SetNextItemWidth(-labelW);
  if (ImGui::InputInt("N", &n, 100, 1000))
    spec.n = std::size_t(std::clamp(n, choices.minN, choices.maxN));
  itemTooltip(choices.nTooltip);

  ImGui::SetNextItemWidth(-labelW);
  const std::uint64_t one = 1;
  ImGui::InputScalar("seed", ImGuiDataType_U64, &spec.seed, &one);

  const bool regenerate = ImGui::Button("Regenerate", ImVec2(-1.0f, 0.0f));
  regenerateRect = lastItemRect();
  return regenerate || switched;
}

void drawCurrentScene(const ScenePanelState& state) {
  if (state.current.empty())
    return;
  ImGui::TextWrapped("showing %s%s", state.current.c_str(), state.domain ? " (its boundary kept)" : "");
  if (state.domain)
    itemTooltip("The file's own mesh, improved as it is: its boundary, holes and cavities stay, and the "
                "boundary vertices are fixed. Load it with --retriangulate on the command line for the "
                "Delaunay mesh of its points instead.");
}

bool drawLoadRow(std::string& path, const char* hint, const char* tooltip, ItemRect& pathRect,
                 ItemRect& loadRect) {
  const float loadW = ImGui::CalcTextSize("Load").x + 2.0f * ImGui::GetStyle().FramePadding.x;
  ImGui::SetNextItemWidth(-loadW - ImGui::GetStyle().ItemSpacing.x);
  const bool enter = ImGui::InputTextWithHint("##path", hint, &path, ImGuiInputTextFlags_EnterReturnsTrue);
  pathRect = lastItemRect();
  itemTooltip(tooltip);
  ImGui::SameLine();
  ImGui::BeginDisabled(path.empty());
  const bool load = (ImGui::Button("Load") || enter) && !path.empty();
  loadRect = lastItemRect();
  ImGui::EndDisabled();
  return load;
}

} // namespace vdt::ui
