#include "panels.h"

#include "panel_inspector.h"
#include "panel_statistics.h"

#include <algorithm>

namespace vdt::ui {

namespace {

bool keyPressed(int key, bool repeat) {
  // IsKeyPressed asserts on an index outside KeysDown; -1 means "off".
  return key >= 0 && key < int(IM_ARRAYSIZE(ImGui::GetIO().KeysDown)) && ImGui::IsKeyPressed(key, repeat);
}

void placeWindow(const PanelRect& r, bool force) {
  const ImGuiCond cond = force ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  ImGui::SetNextWindowPos(r.min, cond);
  ImGui::SetNextWindowSize(ImVec2(r.max.x - r.min.x, r.max.y - r.min.y), cond);
}

} // namespace

PanelLayout defaultLayout(ImVec2 d) {
  // At 1280×800: 307 | 666 | 307 wide, plots 272 high, the mesh 666×528.
  const float left = std::clamp(0.24f * d.x, 280.0f, 360.0f);
  const float right = std::clamp(0.24f * d.x, 280.0f, 360.0f);
  const float bottom = std::clamp(0.34f * d.y, 220.0f, 320.0f);
  PanelLayout l;
  l.controls = {ImVec2(0.0f, 0.0f), ImVec2(left, d.y)};
  l.details = {ImVec2(std::max(left, d.x - right), 0.0f), ImVec2(d.x, std::max(0.0f, d.y - bottom))};
  l.plots = {ImVec2(left, std::max(0.0f, d.y - bottom)), ImVec2(std::max(left, d.x), d.y)};
  l.mesh = {ImVec2(left, 0.0f), ImVec2(l.details.min.x, l.plots.min.y)};
  return l;
}

void handleShortcuts(const PanelInputs& in, PanelState& state, UiCommands& out) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureKeyboard || io.KeyCtrl || io.KeyAlt || io.KeySuper)
    return;
  const KeyMap& k = state.keys;
  if (in.status.hasScene) {
    if (keyPressed(k.playPause, false)) {
      if (in.status.playing)
        out.push(Pause{});
      else
        out.push(Play{});
    }
    // Holding the key keeps stepping, at ImGui's key-repeat rate.
    if (keyPressed(k.step, true) || keyPressed(k.stepAlt, true))
      out.push(Step{state.optimiser.stepCount});
    if (keyPressed(k.reset, false))
      out.push(Reset{});
    if (state.optimiser.options.scheme == Scheme2::Thesis && keyPressed(k.stepVertex, true))
      out.push(StepVertex{});
  }
  if (keyPressed(k.screenshot, false))
    out.push(Screenshot{state.exporting.scale, state.exporting.withPanels});
  if (keyPressed(k.fitView, false))
    out.push(FitView{});
}

void drawPanels(const PanelInputs& in, PanelState& state, UiCommands& out) {
  state.run.observe(in.snapshot);
  const Snapshot2* snap = in.snapshot.get();

  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const bool relayout = display.x != state.layoutDisplaySize.x || display.y != state.layoutDisplaySize.y;
  if (relayout) {
    state.layout = defaultLayout(display);
    state.layoutDisplaySize = display;
  }
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoCollapse;

  placeWindow(state.layout.controls, relayout);
  if (ImGui::Begin("Controls", nullptr, flags)) {
    if (ImGui::CollapsingHeader("Optimiser", ImGuiTreeNodeFlags_DefaultOpen))
      drawOptimiserPanel(in.status, state.optimiser, out);
    if (ImGui::CollapsingHeader("Scene and view", ImGuiTreeNodeFlags_DefaultOpen))
      drawScenePanel(state.scene, state.view, out);
    if (ImGui::CollapsingHeader("Export", ImGuiTreeNodeFlags_DefaultOpen))
      drawExportPanel(state.exporting, out);
    if (!in.message.empty()) {
      ImGui::Separator();
      if (in.messageIsError)
        ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
      ImGui::TextWrapped("%s", in.message.c_str());
      if (in.messageIsError)
        ImGui::PopStyleColor();
    }
    ImGui::Separator();
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("Keys: Space play/pause, N or Right step, R reset, S screenshot, F fit view");
    ImGui::PopStyleColor();
  }
  ImGui::End();

  placeWindow(state.layout.details, relayout);
  if (ImGui::Begin("Mesh", nullptr, flags)) {
    if (ImGui::CollapsingHeader("Statistics", ImGuiTreeNodeFlags_DefaultOpen))
      drawStatisticsPanel(snap, state.run.current(), in.history);
    if (ImGui::CollapsingHeader("Inspector", ImGuiTreeNodeFlags_DefaultOpen))
      drawInspectorPanel(snap, state.view);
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
      drawEnergyPanel(in.status, in.history, state.run, snap, state.energy);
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

  handleShortcuts(in, state, out);
}

} // namespace vdt::ui
