#pragma once
// The definitions of panels.h's templates, instantiated by panels2.cpp and
// panels3.cpp for their dimension, after they define its PanelParts.
#include "ui/panels/panel_plots.h"
#include "ui/panels/panel_timeline.h"
#include "ui/panels/panels.h"
#include "ui/widgets/panel_common.h"

#include <string>
#include <vector>

namespace vdt::ui {

// The words of both dimensions, which PanelParts<Dim>::texts completes.
inline constexpr const char* kFastSchemeTooltip = "fast: all vertices at once, L-BFGS + line search.\n";
inline constexpr const char* kMeshFormatsTooltip = "The format follows the extension: ";
inline constexpr const char* kRunKeysHint =
    "Keys: Space play/pause, N or Right step, V vertex step (thesis), R reset, Left/Home/End timeline, "
    "S screenshot, F fit view, D split view, Tab panels on/off, ";

// The split view's second run as the plots take it (no status: none).
template <int Dim> BesideRun besideRunOf(const SplitInputs<Dim>* split) {
  if (!split)
    return {};
  return {&split->status, split->history, energyName(split->first), energyName(split->energy)};
}

template <int Dim> PanelState<Dim>::PanelState() {
  scene.spec.domain = PanelParts<Dim>::sceneChoices.domains.front();
  exporting.meshPath = PanelParts<Dim>::texts.meshPath;
}

template <int Dim>
void handleShortcuts(const PanelInputs<Dim>& in, PanelState<Dim>& state, UiCommands<Dim>& out) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureKeyboard || io.KeyCtrl || io.KeyAlt || io.KeySuper)
    return;
  if (PanelParts<Dim>::viewShortcuts(state, out))
    return;
  const KeyMap& k = state.keys;
  if (in.status.hasScene) {
    const long frame = in.timeline ? timelineKeyTarget(*in.timeline, in.status, k) : -1;
    if (frame >= 0 && static_cast<std::size_t>(frame) != shownFrameIndex(*in.timeline, in.status))
      out.push(ShowFrame{in.timeline->frames[static_cast<std::size_t>(frame)].id});
    RunRequests run = runKeysPressed(k);
    if (in.status.viewingPast && keyPressed(k.step, true))
      run.step = keyPressed(k.stepAlt, true); // Right moves along the timeline, N still steps
    // Taps queued behind this frame's add up now (a presenter's clicker on
    // a slow frame).
    int steps = 1;
    if (run.step && in.taps)
      steps += in.taps->takeQueued(k.stepAlt) + (in.status.viewingPast ? 0 : in.taps->takeQueued(k.step));
    pushRunCommands(run, in.status.playing, state.optimiser.stepCount * steps, state.optimiser.perFrame, out);
    if (state.optimiser.options.scheme == Scheme::Thesis && keyPressed(k.stepVertex, true)) {
      const int vertexSteps = 1 + (in.taps ? in.taps->takeQueued(k.stepVertex) : 0);
      for (int i = 0; i < vertexSteps; ++i)
        out.push(StepVertex{});
    }
  }
  if (keyPressed(k.screenshot, false))
    out.push(Screenshot{state.exporting.scale, state.exporting.withPanels});
  if (keyPressed(k.fitView, false))
    out.push(FitView{});
  if (keyPressed(k.split, false)) {
    state.optimiser.split = !state.optimiser.split;
    out.push(SetSplit{state.optimiser.split, state.optimiser.splitEnergy});
  }
  if (keyPressed(k.hidePanels, false)) {
    state.panelsHidden = !state.panelsHidden;
    // The mesh area changes now, so that the fit below frames the new one.
    updateLayout(state.layout, state.layoutMadeFor, ImGui::GetFontSize() / 13.0f, state.panelsHidden);
    out.push(FitView{});
  }
}

// "ODT run (right half)": whose figures follow, in the split view.
inline void splitRunHeading(Energy energy, const char* half) {
  ImGui::TextDisabled("%s run (%s half)", energyName(energy), half);
}

// What there is instead of a run's statistics while it has no snapshot.
inline const char* statisticsAbsent(const WorkerStatus& status) {
  return status.hasScene ? "building the scene..." : "no scene loaded";
}

// The statistics: the run's, or in the split view both runs' side by side,
// each column under its energy's name.
template <int Dim> void drawStatistics(const PanelInputs<Dim>& in, const PanelState<Dim>& state) {
  using Parts = PanelParts<Dim>;
  StatisticsRows first, second;
  if (in.snapshot)
    first = Parts::statisticsRows(in, state, false);
  if (in.split && in.split->snapshot)
    second = Parts::statisticsRows(in, state, true);
  std::vector<StatisticsColumn> columns{
      {nullptr, in.snapshot ? &first : nullptr, statisticsAbsent(in.status)}};
  if (in.split) {
    columns[0].heading = energyName(in.split->first);
    columns.push_back({energyName(in.split->energy), in.split->snapshot ? &second : nullptr,
                       statisticsAbsent(in.split->status)});
  }
  drawStatisticsTable("##stats", columns);
}

template <int Dim> void drawPanels(const PanelInputs<Dim>& in, PanelState<Dim>& state, UiCommands<Dim>& out) {
  using Parts = PanelParts<Dim>;
  Parts::beginFrame(in, state);
  // The panels widen with the font (--ui-scale rasterises it larger).
  const float uiScale = ImGui::GetFontSize() / 13.0f;
  const bool relayout = updateLayout(state.layout, state.layoutMadeFor, uiScale, state.panelsHidden);
  if (state.panelsHidden) {
    handleShortcuts(in, state, out);
    return;
  }
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoCollapse;

  placeWindow(state.layout.controls, relayout);
  if (ImGui::Begin("Controls", nullptr, flags)) {
    if (ImGui::CollapsingHeader("Optimiser", ImGuiTreeNodeFlags_DefaultOpen)) {
      const std::string schemeTooltip = std::string(kFastSchemeTooltip) + Parts::texts.thesisTooltip;
      drawOptimiserControls(in.status, state.optimiser, out, schemeTooltip.c_str());
      if (in.timeline)
        drawTimeline(*in.timeline, in.status, out);
      Parts::drawRunStatus(in.status);
      drawWorkerProblems(in.status.hasScene, in.status.error);
    }
    Parts::drawSceneAndView(state, out);
    if (ImGui::CollapsingHeader("Export", Parts::texts.exportHeader)) {
      const std::string formats = std::string(kMeshFormatsTooltip) + Parts::texts.meshExtensions;
      pushExportCommands(drawExportControls(state.exporting, formats.c_str(), Parts::texts.historyFormat),
                         state.exporting, out);
    }
    drawMessage(in.message, in.messageIsError);
    drawKeysHint((std::string(kRunKeysHint) + Parts::texts.viewKeys).c_str());
  }
  ImGui::End();

  placeWindow(state.layout.details, relayout);
  if (ImGui::Begin("Mesh", nullptr, flags)) {
    // In the split view each run has its statistics, under its energy's
    // name; the inspector shows the element picked, in either half.
    if (ImGui::CollapsingHeader("Statistics", ImGuiTreeNodeFlags_DefaultOpen))
      drawStatistics(in, state);
    if (ImGui::CollapsingHeader("Inspector", ImGuiTreeNodeFlags_DefaultOpen)) {
      const bool beside = in.split && in.inspectedPane == 1;
      if (in.split)
        splitRunHeading(beside ? in.split->energy : in.split->first, beside ? "right" : "left");
      Parts::drawInspector(beside ? in.split->snapshot.get() : in.snapshot.get(), state.view,
                           &state.inspectorFieldRect);
    }
  }
  ImGui::End();

  placeWindow(state.layout.plots, relayout);
  // The plots take the height there is; a scrollbar would only ever show
  // the cells' bottom padding.
  if (ImGui::Begin("Plots", nullptr,
                   flags | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) {
    // One ImGui context serves both dimensions' sessions: each keeps its
    // own column widths.
    ImGui::PushID(Dim);
    if (ImGui::BeginTable("##plots", 3, ImGuiTableFlags_Resizable | ImGuiTableFlags_BordersInnerV)) {
      ImGui::TableNextRow();
      for (int column = 0; column < 3; ++column) {
        ImGui::TableSetColumnIndex(column);
        ImGui::PushID(column);
        Parts::drawPlot(column, in, state);
        ImGui::PopID();
      }
      ImGui::EndTable();
    }
    ImGui::PopID();
  }
  ImGui::End();

  handleShortcuts(in, state, out);
}

} // namespace vdt::ui
