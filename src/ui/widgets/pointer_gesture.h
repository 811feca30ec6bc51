#pragma once
// Tells a click from a drag, for the mesh views: a press released within a
// few pixels of where it went down is a click (it picks an element for the
// inspector); once the pointer has gone further it is a drag (orbit, pan),
// and the first drag step is the whole way from the press, so the view
// neither jumps by the slop nor loses it. A hand never presses perfectly
// still, so without the slop every click would also nudge the camera.
//
// Pure logic on pointer positions (window coordinates, any unit), fed once a
// frame; no ImGui, no GL, so tests can drive it.
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace vdt::ui {

class PointerGesture {
public:
  // How far (in the positions' unit) a press may wander and still be a click.
  static constexpr double kClickSlop = 3.0;

  struct Step {
    glm::dvec2 drag{0.0}; // how far to move the view this frame
    bool click = false;   // released without having been a drag: pick at the release
    bool ended = false;   // released this frame (click or not)
  };

  // A button went down at `at` (ignored while another gesture is active).
  void press(int button, glm::dvec2 at) {
    if (active())
      return;
    button_ = button;
    pressAt_ = last_ = at;
    dragging_ = false;
  }

  // This frame's pointer position and whether the gesture's button is still
  // down; nothing happens while no gesture is active.
  Step update(glm::dvec2 at, bool down) {
    Step s;
    if (!active())
      return s;
    if (!dragging_ && glm::length(at - pressAt_) > kClickSlop) {
      dragging_ = true;
      last_ = pressAt_;
    }
    if (dragging_) {
      s.drag = at - last_;
      last_ = at;
    }
    if (!down) {
      s.ended = true;
      s.click = !dragging_;
      button_ = -1;
    }
    return s;
  }

  // Drops the gesture (the scene went away under it).
  void cancel() { button_ = -1; }

  bool active() const { return button_ >= 0; }
  int button() const { return button_; }
  bool dragging() const { return active() && dragging_; }

private:
  int button_ = -1;
  glm::dvec2 pressAt_{0.0}, last_{0.0};
  bool dragging_ = false;
};

} // namespace vdt::ui
