#include "ui/widgets/key_taps.h"

#include <algorithm>
#include <imgui.h>
#include <utility>

namespace vdt::ui {

void KeyTaps::keyEvent(int key, bool down) {
  if (key < 0 || key >= kKeys)
    return;
  const auto k = std::size_t(key);
  down_[k] = down;
  if (down)
    ++unseen_[k];
  if (std::find(active_.begin(), active_.end(), key) == active_.end())
    active_.push_back(key);
}

void KeyTaps::beginFrame(ImGuiIO& io) {
  for (int key : active_) {
    const auto k = std::size_t(key);
    bool show = down_[k];
    if (unseen_[k] > 0) {
      if (shown_[k]) {
        show = false; // the frame up that tells two presses apart
      } else {
        show = true;
        --unseen_[k];
      }
    }
    io.KeysDown[key] = show;
    shown_[k] = show;
  }
  // A key is left to ImGui's backend again once its presses are shown and
  // what it shows is the key's state.
  std::erase_if(active_, [&](int key) {
    const auto k = std::size_t(key);
    return unseen_[k] == 0 && shown_[k] == down_[k];
  });
}

int KeyTaps::takeQueued(int key) {
  if (key < 0 || key >= kKeys)
    return 0;
  return std::exchange(unseen_[std::size_t(key)], 0);
}

} // namespace vdt::ui
