#include "ui/panels/panels2.h"

#include "ui/panels/panel_inspector2.h"
#include "ui/panels/panel_statistics2.h"

namespace vdt::ui {

void handleShortcuts2(const PanelInputs2& in, PanelState2& state, UiCommands2& out) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureKeyboard || io.KeyCtrl || io.KeyAlt || io.KeySuper)
    return;
  const KeyMap& k = state.keys;
  if (in.status.hasScene) {
    pushRunCommands(runKeysPressed(k), in.status.playing, state.optimiser.stepCount, state.optimiser.perFrame,
                    out);
    if (state.optimiser.options.scheme == Scheme::Thesis && keyPressed(k.stepVertex, true))
      out.push(StepVertex{});
  }
  if (keyPressed(k.screenshot, false))
    out.push(Screenshot{state.exporting.scale, state.exporting.withPanels});
  if (keyPressed(k.fitView, false))
    out.push(FitView{});
}

void drawPanels2(const PanelInputs2& in, PanelState2& state, UiCommands2& out) {
  state.run.observe(in.snapshot);
  const Snapshot2* snap = in.snapshot.get();

  const bool relayout = updateLayout(state.layout, state.layoutDisplaySize);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoCollapse;

  placeWindow(state.layout.controls, relayout);
  if (ImGui::Begin("Controls", nullptr, flags)) {
    if (ImGui::CollapsingHeader("Optimiser", ImGuiTreeNodeFlags_DefaultOpen))
      drawOptimiserPanel2(in.status, state.optimiser, out);
    if (ImGui::CollapsingHeader("Scene and view", ImGuiTreeNodeFlags_DefaultOpen))
      drawScenePanel2(state.scene, state.view, out);
    if (ImGui::CollapsingHeader("Export", ImGuiTreeNodeFlags_DefaultOpen))
      drawExportPanel(state.exporting, out);
    drawMessage(in.message, in.messageIsError);
    drawKeysHint(
        "Keys: Space play/pause, N or Right step, V vertex step (thesis), R reset, S screenshot, F fit view, "
        "Ctrl+Q quit. "
        "Mouse: click inspects a triangle, drag pans, wheel zooms.");
  }
  ImGui::End();

  placeWindow(state.layout.details, relayout);
  if (ImGui::Begin("Mesh", nullptr, flags)) {
    if (ImGui::CollapsingHeader("Statistics", ImGuiTreeNodeFlags_DefaultOpen))
      drawStatisticsPanel2(snap, state.run.current(), in.history);
    if (ImGui::CollapsingHeader("Inspector", ImGuiTreeNodeFlags_DefaultOpen))
      drawInspectorPanel2(snap, state.view);
  }
  ImGui::End();

  placeWindow(state.layout.plots, relayout);
  // The plots take the height there is; a scrollbar would only ever show
  // the cells' bottom padding.
  if (ImGui::Begin("Plots", nullptr,
                   flags | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) {
    if (ImGui::BeginTable("##plots", 3, ImGuiTableFlags_Resizable | ImGuiTableFlags_BordersInnerV)) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::PushID("energy");
      drawEnergyPanel2(in.status, in.history, state.run, snap, state.energy);
      ImGui::PopID();
      ImGui::TableSetColumnIndex(1);
      ImGui::PushID("angles");
      drawAngleHistogram(state.run, state.histograms);
      ImGui::PopID();
      ImGui::TableSetColumnIndex(2);
      ImGui::PushID("rho");
      drawCrossRatioHistogram(state.run, state.histograms);
      ImGui::PopID();
      ImGui::EndTable();
    }
  }
  ImGui::End();

  handleShortcuts2(in, state, out);
}

} // namespace vdt::ui
