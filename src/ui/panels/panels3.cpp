#include "ui/panels/panels3.h"

#include "core/tet/quality3.h" // kRegularTetDihedralDeg
#include "ui/panels/panel_inspector3.h"
#include "ui/panels/panel_statistics3.h"
#include "ui/panels/panels_impl.h"

#include <algorithm>
#include <array>

namespace vdt::ui {

namespace {

constexpr std::array<const char*, 2> kDomains3{"cube", "cube-shell"};
constexpr std::array<const char*, kColourBy3Count> kColourNames{"min dihedral angle (deg)", "energy ratio",
                                                                "radius ratio 3r/R"};
constexpr std::array<const char*, 3> kAxes{"x", "y", "z"};

float labelWidth(const char* widest) {
  return ImGui::CalcTextSize(widest).x + ImGui::GetStyle().ItemInnerSpacing.x;
}

} // namespace

const char* colourByName3(ColourBy3 c) {
  return kColourNames[std::size_t(c)];
}

double colourByMax3(ColourBy3 c) {
  return c == ColourBy3::MinDihedral ? kRegularTetDihedralDeg : 1.0;
}

const std::vector<double>& colourValues3(const TetValues3& values, ColourBy3 c) {
  switch (c) {
  case ColourBy3::EnergyRatio:
    return values.energyRatio;
  case ColourBy3::RadiusRatio:
    return values.radiusRatio;
  case ColourBy3::MinDihedral:
    break;
  }
  return values.minDihedralDeg;
}

void drawViewPanel3(ViewSettings3& view, ViewPanelState3& rects, UiCommands3& out) {
  const float labelW = labelWidth("threshold");
  int colour = int(view.colourBy);
  ImGui::SetNextItemWidth(-labelW);
  if (ImGui::Combo("colour", &colour, kColourNames.data(), int(kColourNames.size())))
    view.colourBy = ColourBy3(colour);
  ImGui::Checkbox("wireframe (W)", &view.wireframe);
  rects.wireframeRect = lastItemRect();
  ImGui::SameLine();
  ImGui::Checkbox("legend", &view.showLegend);
  // The checkbox's square is a frame's height wide.
  sameLineIfFits(ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x +
                 buttonWidth("flipped edges"));
  ImGui::Checkbox("flipped edges", &view.showFlipped);
  itemTooltip("Mark the edges flipped in the last iteration (or vertex step): each edge a 2-3 or 4-4 flip "
              "made, thinner each a 3-2 removed; the largest energy gains labelled.");

  ImGui::Checkbox("slice (X)", &view.slice);
  rects.sliceRect = lastItemRect();
  itemTooltip("Cut away the whole tets beyond a plane, to see inside.");
  ImGui::BeginDisabled(!view.slice);
  for (int a = 0; a < 3; ++a) {
    ImGui::SameLine();
    ImGui::RadioButton(kAxes[std::size_t(a)], &view.sliceAxis, a);
  }
  ImGui::SetNextItemWidth(-labelW);
  ImGui::SliderFloat("position", &view.slicePosition, 0.0f, 1.0f, "%.2f");
  rects.sliceSliderRect = lastFrameRect("position");
  itemTooltip("Where the plane lies across the mesh: tets whose centre is beyond it are hidden.");
  ImGui::EndDisabled();
  view.slicePosition = std::clamp(view.slicePosition, 0.0f, 1.0f);

  ImGui::SetNextItemWidth(-labelW);
  ImGui::SliderFloat("shrink", &view.shrink, 0.3f, 1.0f, "%.2f");
  rects.shrinkSliderRect = lastFrameRect("shrink");
  itemTooltip("Tets shrunk towards their centres, so each reads as a solid of its own (1: full size).");
  view.shrink = std::clamp(view.shrink, 0.05f, 1.0f);

  ImGui::Checkbox("only tets worse than", &view.filter);
  rects.filterRect = lastItemRect();
  itemTooltip("Show only the tets whose value (the quantity coloured by) is below the threshold:\n"
              "with the minimum dihedral angle, the slivers.");
  ImGui::BeginDisabled(!view.filter);
  float& threshold = view.filterThreshold[int(view.colourBy)];
  const float hi = float(colourByMax3(view.colourBy));
  ImGui::SetNextItemWidth(-labelW);
  ImGui::SliderFloat("threshold", &threshold, 0.0f, hi,
                     view.colourBy == ColourBy3::MinDihedral ? "%.1f deg" : "%.3f");
  rects.thresholdSliderRect = lastFrameRect("threshold");
  ImGui::EndDisabled();
  threshold = std::clamp(threshold, 0.0f, hi);

  if (ImGui::Button("Fit view (F)"))
    out.push(FitView{});
  rects.fitRect = lastItemRect();
  ImGui::SameLine();
  if (ImGui::Button("Reset view"))
    out.push(ResetView3{});
  rects.resetViewRect = lastItemRect();
  itemTooltip("Back to the default camera angles, fitted.");
}

template <>
const PanelTexts PanelParts<3>::texts{
    "thesis: vertex by vertex, normalised gradient step.",
    ImGuiTreeNodeFlags_None,
    "vdt_mesh.mesh",
    ".mesh (Medit), .node/.ele (TetGen), .vtk",
    nullptr,
    "W wireframe, X slice, Shift+arrows orbit, Ctrl+Q quit. Mouse: left click "
    "inspects a tet, left drag orbits, right or middle drag pans, wheel zooms."};

template <>
const SceneChoices PanelParts<3>::sceneChoices{
    kDomains3,
    "cube: uniform random points in the unit cube.\n"
    "cube-shell: a grid on the cube's surface, random points inside.",
    9,
    10'000'000,
    "Number of points.",
    3,
    "disk-ring",
    "3D points or mesh file",
    ".mesh (Medit) or .ele (TetGen) meshes, improved as they are with their boundary and cavities, or "
    ".xyz .txt .node points; or drop a file on the window."};

template <> void PanelParts<3>::beginFrame(const PanelInputs<3>&, PanelState<3>&) {}

template <> void PanelParts<3>::drawRunStatus(const WorkerStatus& status) {
  ImGui::Text("iterations %d   %s%s", status.iteration, phaseName(status.phase),
              status.converged ? "   converged" : "");
  if (status.converged)
    itemTooltip(("Stopped: " + status.stopReason + ".").c_str());
}

template <> void PanelParts<3>::drawSceneAndView(PanelState<3>& state, UiCommands3& out) {
  if (ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen))
    drawScenePanel(state.scene, sceneChoices, labelWidth("domain"), out);
  if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen))
    drawViewPanel3(state.view, state.viewRects, out);
}

template <>
StatisticsRows PanelParts<3>::statisticsRows(const PanelInputs<3>& in, const PanelState<3>&, bool beside) {
  if (beside)
    return statisticsRows3(*in.split->snapshot, in.split->shownElements, in.split->history);
  return statisticsRows3(*in.snapshot, in.shownElements, in.history);
}

template <> bool PanelParts<3>::drawInspector(const Snapshot3* s, ViewSettings3& view, ItemRect* fieldRect) {
  return drawInspectorPanel3(s, view, fieldRect);
}

template <> void PanelParts<3>::drawPlot(int column, const PanelInputs<3>& in, PanelState<3>& state) {
  const Snapshot3* s = in.snapshot.get();
  const BesideRun run = besideRunOf(in.split);
  const Beside3 beside = in.split ? Beside3{&run, in.split->snapshot.get()} : Beside3{};
  if (column == 0)
    drawEnergyPanel3(in.status, in.history, s, state.plots, beside);
  else if (column == 1)
    drawMinDihedralPanel3(in.status, in.history, s, state.plots, beside);
  else
    drawDihedralHistogram3(s, state.plots, beside);
}

template <> bool PanelParts<3>::viewShortcuts(PanelState<3>& state, UiCommands3& out) {
  const KeyMap3& k = state.keys;
  if (ImGui::GetIO().KeyShift) {
    // Orbit: the scene turns the way the arrow points.
    const double d = k.orbitStepDeg;
    if (keyPressed(k.left, true))
      out.push(Orbit3{d, 0.0});
    if (keyPressed(k.right, true))
      out.push(Orbit3{-d, 0.0});
    if (keyPressed(k.up, true))
      out.push(Orbit3{0.0, d});
    if (keyPressed(k.down, true))
      out.push(Orbit3{0.0, -d});
    return true;
  }
  if (keyPressed(k.wireframe, false))
    state.view.wireframe = !state.view.wireframe;
  if (keyPressed(k.slice, false))
    state.view.slice = !state.view.slice;
  return false;
}

template PanelState<3>::PanelState();
template void drawPanels<3>(const PanelInputs<3>&, PanelState<3>&, UiCommands3&);
template void handleShortcuts<3>(const PanelInputs<3>&, PanelState<3>&, UiCommands3&);

} // namespace vdt::ui
