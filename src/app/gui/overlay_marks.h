#pragma once
// Marks the views draw over the mesh with ImGui's draw lists, in window
// coordinates: the same look in 2D and 3D.
#include <algorithm>
#include <cstddef>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <imgui.h>
#include <span>
#include <string>
#include <vector>

namespace vdt {

inline constexpr ImU32 kMarkColour = IM_COL32(220, 20, 60, 255); // crimson: moves and gradients
// Flipped edges: Style2::flippedColor's orange-red (absent from viridis), and
// the fainter tint of the flips of the states shown just before, fading with
// their age (0 the state before the one on show) while a run plays.
inline constexpr ImU32 kFlipColour = IM_COL32(255, 69, 0, 255);
inline ImU32 fadedFlipColour(std::size_t age) {
  return IM_COL32(255, 80, 40, int(150 / (age + 2)));
}

// The flip marks of the state on show and of the three states shown before
// it (newest first), for the fading while a run plays; the 2D and 3D views
// each keep one. A later iteration pushes the current marks into the
// history; any other state (a reset, the timeline's past) starts afresh.
template <class Mark> class RecentMarks {
public:
  static constexpr std::size_t kKept = 3;
  // The next state's marks go into the list returned, emptied.
  std::vector<Mark>& next(bool later) {
    if (!later)
      recent_.clear();
    else if (!current_.empty())
      recent_.insert(recent_.begin(), std::move(current_));
    if (recent_.size() > kKept)
      recent_.resize(kKept);
    current_.clear();
    return current_;
  }
  const std::vector<Mark>& current() const { return current_; }
  const std::vector<std::vector<Mark>>& recent() const { return recent_; }

private:
  std::vector<Mark> current_;
  std::vector<std::vector<Mark>> recent_;
};

// A line from `from` to `to` with a head at `to` (no head when shorter than
// the head: seen end-on, an arrow has no direction to show).
void drawArrow(ImDrawList* dl, ImVec2 from, ImVec2 to, ImU32 colour = kMarkColour);
// White text on a dark shadow: readable on every colour of the colour map.
void drawLabel(ImDrawList* dl, ImVec2 at, const std::string& text);
// A flip's energy gain and where its edge's middle is on screen.
struct GainLabel {
  ImVec2 at;
  float gain;
};
// Labels the largest gains (either sign) first, ties in the order given,
// at most `most`, each above and right of its point: they say where the
// repair mattered most. A label that would cover one already drawn is left
// out, since two gains on top of each other read as neither.
void drawGainLabels(ImDrawList* dl, std::vector<GainLabel> labels, std::size_t most);

// A vertex step: where the vertex was (ring), where it went (dot), the move
// between them and a label beside the dot.
void drawVertexMove(ImDrawList* dl, ImVec2 from, ImVec2 to, const std::string& label);
// "vertex 12 (3 done)" for a thesis step, "vertex 12 dragged, dE -8.4e-01"
// for one moved by hand (energyChange: since the drag began; NaN: not said).
std::string vertexMoveLabel(unsigned vertex, std::size_t verticesDone, bool moved, bool dragged = false,
                            double energyChange = 0.0);

// The factor that draws the energy gradients at a simplex's corners so that
// the longest arrow is 40% of its longest edge; 0 when every gradient is zero.
template <class Vec> double gradientArrowScale(std::span<const Vec> corners, std::span<const Vec> gradients) {
  double longestEdge = 0.0, longestGrad = 0.0;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    for (std::size_t j = i + 1; j < corners.size(); ++j)
      longestEdge = std::max(longestEdge, glm::length(corners[j] - corners[i]));
    longestGrad = std::max(longestGrad, glm::length(gradients[i]));
  }
  return longestGrad > 0.0 ? 0.4 * longestEdge / longestGrad : 0.0;
}

} // namespace vdt
