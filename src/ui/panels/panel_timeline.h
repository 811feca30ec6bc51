#pragma once
// The timeline under the run buttons: a slider over every state the run
// kept (optim/worker/timeline.h), buttons to the first, previous, next and
// newest state, "Resume from here", and what the states cost in memory.
// The same for both dimensions.
#include "optim/worker/optimization_worker.h"
#include "ui/panels/ui_commands.h"
#include "ui/widgets/panel_common.h"

#include <cstddef>
#include <string>

namespace vdt::ui {

// Index into timeline.frames of the frame shown (the newest when not
// viewing the past, or when the frame shown has been thinned away).
std::size_t shownFrameIndex(const TimelineInfo& timeline, const WorkerStatus& status);

// "iteration 12", "iteration 3 + 5 vertex steps", "iteration 7, vertex dragged".
std::string frameLabel(const TimelineMark& mark);

// "41 states, 3.2 MB of 512 MB (78 KB per iteration)", with the frames
// thinned when there were any.
std::string timelineCostLine(const TimelineInfo& timeline);

// The frame a timeline key asks for this frame (Left: back, Right while
// viewing the past: forward, Home: first, End: newest), or -1.
long timelineKeyTarget(const TimelineInfo& timeline, const WorkerStatus& status, const KeyMap& keys);

// Draws the timeline; a frame chosen is pushed as ShowFrame (while the
// slider is dragged too: the worker keeps only the newest request).
template <class Commands>
void drawTimeline(const TimelineInfo& timeline, const WorkerStatus& status, Commands& out) {
  if (timeline.frames.empty())
    return;
  const std::size_t shown = shownFrameIndex(timeline, status);
  const int last = static_cast<int>(timeline.frames.size()) - 1;
  int index = static_cast<int>(shown);
  const std::string shownLabel = frameLabel(timeline.frames[shown]);
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::SliderInt("##timeline", &index, 0, last, shownLabel.c_str(), ImGuiSliderFlags_AlwaysClamp) &&
      index != static_cast<int>(shown))
    out.push(ShowFrame{timeline.frames[static_cast<std::size_t>(index)].id});
  itemTooltip("The timeline: drag to show any past state of the run. Play, Step, a vertex step or a "
              "drag goes on from the state shown and drops the ones after it.");
  index = static_cast<int>(shown);
  bool first = true;
  auto button = [&](const char* label, int target, const char* tip) {
    if (!first)
      ImGui::SameLine();
    first = false;
    ImGui::BeginDisabled(target == index);
    if (ImGui::Button(label))
      out.push(ShowFrame{timeline.frames[static_cast<std::size_t>(target)].id});
    ImGui::EndDisabled();
    itemTooltip(tip);
  };
  button("|<", 0, "The first state: iteration 0 (Home).");
  button("<", std::max(0, index - 1), "One state back (Left arrow).");
  button(">", std::min(last, index + 1), "One state forward (Right arrow while looking back).");
  button(">|", last, "The newest state: the run as it stands (End).");
  ImGui::SameLine();
  ImGui::BeginDisabled(!status.viewingPast);
  if (ImGui::Button("Resume here"))
    out.push(ResumeHere{});
  ImGui::EndDisabled();
  itemTooltip("Drop the states after this one and go on from it (Play and Step do the same).");
  if (status.viewingPast) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.8f, 0.3f, 1.0f));
    ImGui::TextWrapped("looking back: the run is at iteration %d", status.iteration);
    ImGui::PopStyleColor();
  }
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("%s", timelineCostLine(timeline).c_str());
  ImGui::PopStyleColor();
}

} // namespace vdt::ui
