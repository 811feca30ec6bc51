#include "panel_optimiser.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace vdt::ui {

namespace {

const char* phaseName(WorkerPhase2 p) {
  switch (p) {
  case WorkerPhase2::Idle:
    return "idle";
  case WorkerPhase2::Preparing:
    return "preparing";
  case WorkerPhase2::Iterating:
    return "iterating";
  case WorkerPhase2::Publishing:
    return "publishing";
  }
  return "?";
}

// The two schemes' ε mean different things (mesh units vs a fraction of
// the local edge length), hence their own ranges.
void stepRange(Scheme2 scheme, double& lo, double& hi) {
  if (scheme == Scheme2::Thesis) {
    lo = 1e-6;
    hi = 1e-1;
  } else {
    lo = 1e-3;
    hi = 1.0;
  }
}

} // namespace

double defaultStep(Scheme2 scheme) {
  return scheme == Scheme2::Thesis ? 1e-3 : 0.1;
}

void drawOptimiserPanel(const WorkerStatus2& status, OptimiserPanelState& state, UiCommands& out) {
  const float buttonW = ImGui::CalcTextSize("Pause (Space)").x + 2.0f * ImGui::GetStyle().FramePadding.x;

  ImGui::BeginDisabled(!status.hasScene);
  // "###" keeps one ID while the label flips, so a click that starts on
  // "Play" and ends on "Pause" still counts.
  if (ImGui::Button(status.playing ? "Pause (Space)###playpause" : "Play (Space)###playpause",
                    ImVec2(buttonW, 0.0f))) {
    if (status.playing)
      out.push(Pause{});
    else
      out.push(Play{});
  }
  state.playPauseRect = lastItemRect();
  if (status.converged && !status.playing)
    itemTooltip("Converged: Play does nothing until Reset or new options; Step still iterates.");

  ImGui::SameLine();
  if (ImGui::Button("Step (N)"))
    out.push(Step{state.stepCount});
  state.stepRect = lastItemRect();
  itemTooltip("Run this many iterations, then pause (also the Right arrow).");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::CalcTextSize("00000").x + 2.0f * ImGui::GetStyle().FramePadding.x);
  if (ImGui::InputInt("##stepcount", &state.stepCount, 0, 0))
    state.stepCount = std::clamp(state.stepCount, 1, 100000);
  itemTooltip("Iterations per Step");

  ImGui::SameLine();
  if (ImGui::Button("Reset (R)"))
    out.push(Reset{});
  state.resetRect = lastItemRect();
  itemTooltip("Back to iteration 0 of this scene, paused.");
  if (state.options.scheme == Scheme2::Thesis) {
    if (ImGui::Button("Step vertex (V)"))
      out.push(StepVertex{});
    state.stepVertexRect = lastItemRect();
    itemTooltip("Thesis scheme, for teaching: move the next vertex only; the vertex, its move\n"
                "and the edges its flips changed are highlighted.");
  } else {
    state.stepVertexRect = {};
  }
  ImGui::EndDisabled();

  // Options. Sliders send SetOptions when released, not while dragging:
  // every change rebuilds the optimiser and empties its L-BFGS memory.
  Optimizer2Options& o = state.options;
  bool send = false;
  int scheme = o.scheme == Scheme2::Thesis ? 1 : 0;
  const char* schemes[] = {"fast", "thesis"};
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("tolerance").x - ImGui::GetStyle().ItemInnerSpacing.x);
  if (ImGui::Combo("scheme", &scheme, schemes, 2)) {
    o.scheme = scheme == 1 ? Scheme2::Thesis : Scheme2::Fast;
    o.step = 0.0; // the other scheme's ε has another unit: take its default
    send = true;
  }
  itemTooltip("fast: all vertices at once, L-BFGS + line search.\n"
              "thesis: Algorithm 2, vertex by vertex, normalised gradient step.");

  // ImGui 1.86 derives a log slider's smallest distinguishable value from
  // the format's decimals, and takes %e as "-1 decimals" (10): a %e format
  // would break the slider below 10. Hence %f with enough decimals for the
  // range, and decades for the tolerance.
  double lo = 0.0, hi = 0.0;
  stepRange(o.scheme, lo, hi);
  double eps = o.step > 0.0 ? o.step : defaultStep(o.scheme);
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("tolerance").x - ImGui::GetStyle().ItemInnerSpacing.x);
  if (ImGui::SliderScalar("step eps", ImGuiDataType_Double, &eps, &lo, &hi,
                          o.scheme == Scheme2::Thesis ? "%.7f" : "%.4f", ImGuiSliderFlags_Logarithmic))
    o.step = eps;
  send |= ImGui::IsItemDeactivatedAfterEdit();
  state.stepSliderRect = lastFrameRect("step eps");
  itemTooltip(o.scheme == Scheme2::Thesis ? "Step eps in mesh units (Ctrl+click to type)."
                                          : "First trial step as a fraction of the local edge length "
                                            "(Ctrl+click to type).");

  int decade = int(std::lround(std::log10(o.tol > 0.0 ? o.tol : 1e-10)));
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("tolerance").x - ImGui::GetStyle().ItemInnerSpacing.x);
  if (ImGui::SliderInt("tolerance", &decade, -16, -2, "1e%d"))
    o.tol = std::pow(10.0, decade);
  send |= ImGui::IsItemDeactivatedAfterEdit();
  state.tolRect = lastFrameRect("tolerance");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Stop when the relative energy change falls below %.3g.", o.tol);

  const int maxThreads = std::max(1, int(std::thread::hardware_concurrency()));
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("tolerance").x - ImGui::GetStyle().ItemInnerSpacing.x);
  ImGui::SliderInt("threads", &o.threads, 0, maxThreads, o.threads == 0 ? "all" : "%d");
  send |= ImGui::IsItemDeactivatedAfterEdit();
  itemTooltip("Threads for energy and gradient; 0 = all cores. Results do not depend on it.");
  if (send)
    out.push(SetOptions{o});

  ImGui::Text("iterations %d   %s", status.iteration, phaseName(status.phase));
  ImGui::Text("converged: %s", status.converged ? "yes" : "no");
  if (!status.hasScene)
    ImGui::TextDisabled("no scene loaded");
  if (!status.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
    ImGui::TextWrapped("error: %s", status.error.c_str());
    ImGui::PopStyleColor();
  }
}

} // namespace vdt::ui
