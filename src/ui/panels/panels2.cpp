#include "ui/panels/panels2.h"

#include "ui/panels/panel_inspector2.h"
#include "ui/panels/panel_statistics2.h"
#include "ui/panels/panels_impl.h"

#include <array>

namespace vdt::ui {

namespace {

// The 2D domains of SPEC §2 (scenes.h).
constexpr std::array<const char*, 3> kDomains{"disk", "disk-ring", "square"};
constexpr std::array<const char*, 3> kColourBy{"energy ratio", "min angle", "radius ratio 2r/R"};

} // namespace

void drawViewPanel2(ViewSettings2& view, ViewPanelState2& rects, float labelW, UiCommands2& out) {
  int colour = int(view.colourBy);
  ImGui::SetNextItemWidth(-labelW);
  if (ImGui::Combo("colour by", &colour, kColourBy.data(), int(kColourBy.size())))
    view.colourBy = ColourBy2(colour);
  ImGui::Checkbox("edges", &view.showEdges);
  ImGui::SameLine();
  ImGui::Checkbox("fixed vertices", &view.showFixed);
  ImGui::Checkbox("flipped edges", &view.showFlipped);
  itemTooltip("Highlight the edges flipped in the last iteration.");
  ImGui::SameLine();
  ImGui::Checkbox("legend", &view.showLegend);
  ImGui::Checkbox("circumcircle of the inspected triangle", &view.showCircumcircle);
  itemTooltip("The empty-circle property: in a Delaunay mesh no vertex lies inside a triangle's circumcircle "
              "(one that does is marked).");
  if (ImGui::Button("Fit view (F)"))
    out.push(FitView{});
  rects.fitRect = lastItemRect();
}

template <>
const PanelTexts PanelParts<2>::texts{
    "thesis: Algorithm 2, vertex by vertex, normalised gradient step.",
    ImGuiTreeNodeFlags_DefaultOpen,
    "vdt_mesh.off",
    ".off .obj .ply",
    "iteration,energy,max_displacement,flips,seconds (as history.csv of vdt optimize)",
    "Ctrl+Q quit. Mouse: click inspects a triangle, drag pans, wheel zooms."};

template <>
const SceneChoices PanelParts<2>::sceneChoices{
    kDomains,
    nullptr,
    3,
    100'000'000,
    "Number of random points.",
    2,
    "cube",
    "mesh or points file",
    ".off .obj .ply meshes, improved as they are with their boundary and holes, .poly planar graphs (their "
    "constrained Delaunay mesh), or .xyz .txt .node points; "
    "or drop a file on the window."};

template <> void PanelParts<2>::beginFrame(const PanelInputs<2>& in, PanelState<2>& state) {
  state.plots.run.observe(in.snapshot);
  if (in.split)
    state.plots.besideRun.observe(in.split->snapshot);
  else if (!state.plots.besideRun.iterations().empty())
    state.plots.besideRun.clear();
}

template <> void PanelParts<2>::drawRunStatus(const WorkerStatus& status) {
  ImGui::Text("iterations %d   %s", status.iteration, phaseName(status.phase));
  ImGui::Text("converged: %s", status.converged ? "yes" : "no");
  if (status.converged)
    itemTooltip(("Stopped: " + status.stopReason + ".").c_str());
}

template <> void PanelParts<2>::drawSceneAndView(PanelState<2>& state, UiCommands2& out) {
  if (!ImGui::CollapsingHeader("Scene and view", ImGuiTreeNodeFlags_DefaultOpen))
    return;
  const float labelW = ImGui::CalcTextSize("colour by").x + ImGui::GetStyle().ItemInnerSpacing.x;
  drawScenePanel(state.scene, sceneChoices, labelW, out);
  ImGui::Separator();
  drawViewPanel2(state.view, state.viewRects, labelW, out);
}

template <>
StatisticsRows PanelParts<2>::statisticsRows(const PanelInputs<2>& in, const PanelState<2>& state,
                                             bool beside) {
  if (beside)
    return statisticsRows2(*in.split->snapshot, state.plots.besideRun.current(), in.split->history);
  return statisticsRows2(*in.snapshot, state.plots.run.current(), in.history);
}

template <> bool PanelParts<2>::drawInspector(const Snapshot2* s, ViewSettings2& view, ItemRect* fieldRect) {
  return drawInspectorPanel2(s, view, fieldRect);
}

template <> void PanelParts<2>::drawPlot(int column, const PanelInputs<2>& in, PanelState<2>& state) {
  PlotsState2& p = state.plots;
  const BesideRun run = besideRunOf(in.split);
  const Beside2 beside = in.split ? Beside2{&run, &p.besideRun} : Beside2{};
  if (column == 0)
    drawEnergyPanel2(in.status, in.history, p.run, in.snapshot.get(), p.energy, beside);
  else if (column == 1)
    drawAngleHistogram2(p.run, p.histograms, beside);
  else
    drawCrossRatioHistogram2(p.run, p.histograms, beside);
}

template <> bool PanelParts<2>::viewShortcuts(PanelState<2>&, UiCommands2&) {
  return false; // the 2D view has no keys of its own
}

template PanelState<2>::PanelState();
template void drawPanels<2>(const PanelInputs<2>&, PanelState<2>&, UiCommands2&);
template void handleShortcuts<2>(const PanelInputs<2>&, PanelState<2>&, UiCommands2&);

} // namespace vdt::ui
