#pragma once
// Keeps key taps that begin and end between two frames. ImGui 1.86 reads
// io.KeysDown once a frame, so a key pressed and released before the next
// frame (a presenter's clicker sends taps of a few milliseconds; a frame of
// 10^5 elements under software rendering takes a tenth of a second) was
// never seen pressed, and two taps within one frame were one. The window's
// key callback reports every press and release here; before each frame,
// beginFrame shows ImGui each press it has not seen yet: the key reads as
// down for one frame, with a frame up between two presses of one key.
#include <array>
#include <vector>

struct ImGuiIO;

namespace vdt::ui {

class KeyTaps {
public:
  // A key went down (true) or up (false), as GLFW reports it (key codes
  // below 512, those of io.KeysDown; others are ignored).
  void keyEvent(int key, bool down);
  // Before ImGui::NewFrame(): sets io.KeysDown of the keys with presses
  // still to show, and of those shown down for a tap already released.
  void beginFrame(ImGuiIO& io);
  // The presses of `key` still queued behind the one shown this frame,
  // taken all at once: a shortcut that adds up (Step, a vertex step) acts
  // on them now rather than one every other frame, which a slow frame (10^5
  // tets under software rendering on a loaded machine) would make seconds.
  int takeQueued(int key);

private:
  static constexpr int kKeys = 512;
  std::array<bool, kKeys> down_{};  // as the last event left each key
  std::array<int, kKeys> unseen_{}; // presses ImGui has yet to see
  std::array<bool, kKeys> shown_{}; // what the last frame showed ImGui
  std::vector<int> active_;         // keys whose io.KeysDown this class sets
};

} // namespace vdt::ui
