#pragma once
// The 3D view's marks of the Delaunay repair's flips (the 2D view's
// drawFlipGains, in 3D): the edges flipped by the state on show in the flip
// colour, each a 2-3 or 4-4 made at full width, each a 3-2 removed thinner;
// the largest energy gains labelled beside their edges, none over another;
// and, while a run plays, the flips of the three states shown before fading
// out, so a run shows where the repair has been working.
#include "app/gui/overlay_marks.h"
#include "optim/worker/snapshot3.h"

#include <functional>
#include <glm/vec3.hpp>
#include <imgui.h>
#include <optional>
#include <vector>

namespace vdt {

class FlipMarks3 {
public:
  // More labels would hide the mesh; the largest gains (either sign) say
  // where the repair mattered most.
  static constexpr std::size_t kLabels = 12;

  // Takes the flips of the snapshot on show, once per snapshot: a later
  // iteration's pushes those before it into the fading history; any other
  // (a reset, the timeline's past) starts the history afresh.
  void show(const SnapshotPtr3& snapshot);

  // A mesh point's place in window coordinates, or none behind the eye.
  using Project = std::function<std::optional<ImVec2>(const glm::dvec3&)>;
  // Whether the view keeps a point (the slice cuts away one side).
  using Keeps = std::function<bool(const glm::dvec3&)>;
  // The fading history only while playing: which earlier states a frame saw
  // depends on the machine's speed, and a paused picture must be the same
  // every time (--until-iteration K).
  void draw(ImDrawList* dl, bool playing, const Project& toScreen, const Keeps& kept) const;

private:
  struct Shown {
    glm::dvec3 a, b; // the edge's ends where the state had them
    float gain;
    bool removed;
  };
  SnapshotPtr3 of_; // the snapshot marks_.current() is of
  RecentMarks<Shown> marks_;
};

} // namespace vdt
