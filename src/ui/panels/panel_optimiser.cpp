#include "ui/panels/panel_optimiser.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace vdt::ui {

namespace {

// The two schemes' ε mean different things (mesh units vs a fraction of
// the local edge length), hence their own ranges.
void stepRange(Scheme scheme, double& lo, double& hi) {
  if (scheme == Scheme::Thesis) {
    lo = 1e-6;
    hi = 1e-1;
  } else {
    lo = 1e-3;
    hi = 1.0;
  }
}

float optionLabelWidth() {
  return ImGui::CalcTextSize("tolerance").x + ImGui::GetStyle().ItemInnerSpacing.x;
}

} // namespace

const char* phaseName(WorkerPhase p) {
  switch (p) {
  case WorkerPhase::Idle:
    return "idle";
  case WorkerPhase::Preparing:
    return "preparing";
  case WorkerPhase::Iterating:
    return "iterating";
  case WorkerPhase::Publishing:
    return "publishing";
  }
  return "?";
}

RunRequests drawRunButtons(bool playing, bool converged, int& stepCount, int& perFrame,
                           ItemRect& playPauseRect, ItemRect& stepRect, ItemRect& resetRect,
                           ItemRect& perFrameRect) {
  RunRequests r;
  const float buttonW = ImGui::CalcTextSize("Pause (Space)").x + 2.0f * ImGui::GetStyle().FramePadding.x;
  // "###" keeps one ID while the label flips, so a click that starts on
  // "Play" and ends on "Pause" still counts.
  r.playPause = ImGui::Button(playing ? "Pause (Space)###playpause" : "Play (Space)###playpause",
                              ImVec2(buttonW, 0.0f));
  playPauseRect = lastItemRect();
  if (converged && !playing)
    itemTooltip("Converged: Play does nothing until Reset or new options; Step still iterates.");
  else if (!playing)
    itemTooltip("Iterate until paused or converged; from a past state of the timeline, go on from it.");

  ImGui::SameLine();
  r.step = ImGui::Button("Step (N)");
  stepRect = lastItemRect();
  itemTooltip("Run this many iterations, then pause (also the Right arrow).");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::CalcTextSize("00000").x + 2.0f * ImGui::GetStyle().FramePadding.x);
  if (ImGui::InputInt("##stepcount", &stepCount, 0, 0))
    stepCount = std::clamp(stepCount, 1, 100000);
  itemTooltip("Iterations per Step");

  sameLineIfFits(buttonWidth("Reset (R)"));
  r.reset = ImGui::Button("Reset (R)");
  resetRect = lastItemRect();
  itemTooltip("Back to iteration 0 of this scene, paused.");

  // Slow motion for watching a run: at most this many iterations between
  // two displayed frames (0: the worker runs free, the window shows its newest).
  r.paceChanged =
      ImGui::SliderInt("pace", &perFrame, 0, 20, perFrame == 0 ? "as fast as possible" : "%d per frame");
  perFrameRect = lastItemRect();
  perFrame = std::clamp(perFrame, 0, 20);
  itemTooltip("While playing: iterations per displayed frame (0: no limit).");
  return r;
}

RunRequests runKeysPressed(const KeyMap& k) {
  RunRequests r;
  r.playPause = keyPressed(k.playPause, false);
  // Holding the key keeps stepping, at ImGui's key-repeat rate.
  r.step = keyPressed(k.step, true) || keyPressed(k.stepAlt, true);
  r.reset = keyPressed(k.reset, false);
  return r;
}

bool drawSchemeOptions(Energy& energy, Scheme& scheme, double& step, double& tol, bool& stepSchedule,
                       const char* schemeTooltip, const SchemeOptionRects& rects) {
  bool send = false;
  const float labelW = optionLabelWidth();
  int which = static_cast<int>(energy);
  const char* energies[] = {"hyperbolic volume", "ODT", "CVT (Lloyd)"};
  ImGui::SetNextItemWidth(-labelW);
  if (ImGui::Combo("energy", &which, energies, 3)) {
    energy = static_cast<Energy>(which);
    send = true;
  }
  itemTooltip(
      "hyperbolic volume: each simplex's energy is the volume of the ideal hyperbolic simplex over it "
      "(Lobachevsky terms for triangles, the ideal 4-simplex volume for tets), raised by gradient "
      "ascent.\nODT: each vertex moves to the area- (volume-) weighted mean of its simplices' "
      "circumcentres (Chen and Xu).\nCVT: each vertex moves to the centroid of its Voronoi cell "
      "(Lloyd).\nAll three keep the mesh Delaunay by flips; the energy shown is the hyperbolic one, "
      "the yardstick they are compared by.");
  if (energy != Energy::Hyperbolic)
    ImGui::BeginDisabled(); // the scheme and its step are the hyperbolic energy's
  int index = scheme == Scheme::Thesis ? 1 : 0;
  const char* schemes[] = {"fast", "thesis"};
  ImGui::SetNextItemWidth(-labelW);
  if (ImGui::Combo("scheme", &index, schemes, 2)) {
    scheme = index == 1 ? Scheme::Thesis : Scheme::Fast;
    step = 0.0; // the other scheme's ε has another unit: take its default
    send = true;
  }
  *rects.scheme = lastItemRect();
  itemTooltip(schemeTooltip);

  // ImGui 1.86 derives a log slider's smallest distinguishable value from
  // the format's decimals, and takes %e as "-1 decimals" (10): a %e format
  // would break the slider below 10. Hence %f with enough decimals for the
  // range, and decades for the tolerance.
  const bool thesis = scheme == Scheme::Thesis;
  double lo = 0.0, hi = 0.0;
  stepRange(scheme, lo, hi);
  double eps = step > 0.0 ? step : defaultStep(scheme);
  ImGui::SetNextItemWidth(-labelW);
  if (ImGui::SliderScalar("step eps", ImGuiDataType_Double, &eps, &lo, &hi, thesis ? "%.7f" : "%.4f",
                          ImGuiSliderFlags_Logarithmic))
    step = eps;
  send |= ImGui::IsItemDeactivatedAfterEdit();
  *rects.stepSlider = lastFrameRect("step eps");
  itemTooltip(thesis ? "Step eps in mesh units (Ctrl+click to type)."
                     : "First trial step as a fraction of the local edge length (Ctrl+click to type).");
  if (thesis) {
    send |= ImGui::Checkbox("halve eps when the energy stalls", &stepSchedule);
    itemTooltip(
        "The eps schedule: after a sweep that brings no new highest energy, eps is halved, and the run "
        "stops once eps is 1/1024 of its start.\nOff (the thesis' method), eps stays fixed and the run "
        "stops after 10 sweeps without a new highest energy.");
  }

  if (energy != Energy::Hyperbolic)
    ImGui::EndDisabled();

  int decade = int(std::lround(std::log10(tol > 0.0 ? tol : 1e-10)));
  ImGui::SetNextItemWidth(-labelW);
  if (ImGui::SliderInt("tolerance", &decade, -16, -2, "1e%d"))
    tol = std::pow(10.0, decade);
  send |= ImGui::IsItemDeactivatedAfterEdit();
  *rects.tol = lastFrameRect("tolerance");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Stop when the relative energy change falls below %.3g.", tol);
  return send;
}

bool drawThreadsOption(int& threads) {
  const int maxThreads = std::max(1, int(std::thread::hardware_concurrency()));
  ImGui::SetNextItemWidth(-optionLabelWidth());
  ImGui::SliderInt("threads", &threads, 0, maxThreads, threads == 0 ? "all" : "%d");
  const bool send = ImGui::IsItemDeactivatedAfterEdit();
  itemTooltip("Threads for energy and gradient; 0 = all cores. Results do not depend on it.");
  return send;
}

bool drawSplitOption(bool& split, Energy& energy, ItemRect& rect) {
  bool changed = ImGui::Checkbox("split view (D)", &split);
  rect = lastItemRect();
  itemTooltip("Two energies on the same scene side by side: the left half runs the energy above, the right "
              "half this one; Play, Step and Reset drive both, and the plots show both runs.");
  ImGui::SameLine();
  int which = static_cast<int>(energy);
  const char* energies[] = {"hyperbolic", "ODT", "CVT"};
  ImGui::SetNextItemWidth(-optionLabelWidth());
  if (ImGui::Combo("beside", &which, energies, 3)) {
    energy = static_cast<Energy>(which);
    changed = true;
  }
  itemTooltip("The energy of the run in the right half of the split view.");
  return changed;
}

bool drawStepVertexButton(bool thesis, ItemRect& rect) {
  if (!thesis) {
    rect = {};
    return false;
  }
  const bool clicked = ImGui::Button("Step vertex (V)");
  rect = lastItemRect();
  itemTooltip("Thesis scheme, for teaching: move the next vertex only; the vertex, its move\n"
              "and what its flips changed are highlighted.");
  return clicked;
}

void drawWorkerProblems(bool hasScene, const std::string& error) {
  if (!hasScene)
    ImGui::TextDisabled("no scene loaded");
  if (!error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
    ImGui::TextWrapped("error: %s", error.c_str());
    ImGui::PopStyleColor();
  }
}

} // namespace vdt::ui
