// Key taps shorter than a frame: a press released before the next frame
// still reads as one press, for exactly one frame; several taps between two
// frames are as many presses, one frame apart; held keys read as held.
#include "headless_panels.h"
#include "ui/widgets/key_taps.h"

#include <gtest/gtest.h>
#include <imgui.h>

namespace vdt::ui {
namespace {

constexpr int kKeyN = 78; // GLFW_KEY_N
constexpr int kKeyR = 82; // GLFW_KEY_R

class KeyTapsTest : public HeadlessPanels {
protected:
  void drawFrame() override {}

  // What the window does with a key event: ImGui's backend sets KeysDown,
  // then the latch hears of it.
  void event(int key, bool down) {
    ImGui::GetIO().KeysDown[key] = down;
    taps_.keyEvent(key, down);
  }
  // One frame; true when `key` reads as pressed in it.
  bool framePresses(int key) {
    taps_.beginFrame(ImGui::GetIO());
    ImGui::NewFrame();
    const bool pressed = ImGui::IsKeyPressed(key, false);
    ImGui::EndFrame();
    return pressed;
  }

  KeyTaps taps_;
};

TEST_F(KeyTapsTest, ATapBetweenTwoFramesIsOnePress) {
  EXPECT_FALSE(framePresses(kKeyN));
  event(kKeyN, true);
  event(kKeyN, false); // released before the frame
  EXPECT_TRUE(framePresses(kKeyN)) << "the tap is seen";
  EXPECT_FALSE(framePresses(kKeyN)) << "and seen once";
  EXPECT_FALSE(ImGui::GetIO().KeysDown[kKeyN]) << "the key is up again after its frame";
}

TEST_F(KeyTapsTest, WithoutTheLatchATapIsLost) {
  // The failure the latch exists for: ImGui alone never sees this press.
  ImGui::GetIO().KeysDown[kKeyN] = true;
  ImGui::GetIO().KeysDown[kKeyN] = false;
  ImGui::NewFrame();
  EXPECT_FALSE(ImGui::IsKeyPressed(kKeyN, false));
  ImGui::EndFrame();
}

TEST_F(KeyTapsTest, AHeldKeyIsLeftAlone) {
  event(kKeyR, true);
  EXPECT_TRUE(framePresses(kKeyR));
  EXPECT_FALSE(framePresses(kKeyR)) << "held: one press, no repeat asked for";
  EXPECT_TRUE(ImGui::GetIO().KeysDown[kKeyR]);
  event(kKeyR, false);
  EXPECT_FALSE(framePresses(kKeyR));
  EXPECT_FALSE(ImGui::GetIO().KeysDown[kKeyR]);
}

TEST_F(KeyTapsTest, ATapWhileAnotherKeyIsHeldKeepsBoth) {
  event(kKeyR, true);
  framePresses(kKeyR);
  event(kKeyN, true);
  event(kKeyN, false);
  EXPECT_TRUE(framePresses(kKeyN));
  EXPECT_TRUE(ImGui::GetIO().KeysDown[kKeyR]);
  framePresses(kKeyN);
  EXPECT_TRUE(ImGui::GetIO().KeysDown[kKeyR]) << "releasing the latched tap does not release the held key";
  EXPECT_FALSE(ImGui::GetIO().KeysDown[kKeyN]);
}

TEST_F(KeyTapsTest, ThreeTapsBeforeAFrameAreThreePresses) {
  for (int k = 0; k < 3; ++k) {
    event(kKeyN, true);
    event(kKeyN, false);
  }
  int presses = 0;
  for (int frame = 0; frame < 8; ++frame)
    presses += framePresses(kKeyN) ? 1 : 0;
  EXPECT_EQ(presses, 3);
  EXPECT_FALSE(ImGui::GetIO().KeysDown[kKeyN]);
}

TEST_F(KeyTapsTest, ATapAndAHoldBeforeAFrameArePressedTwiceThenHeld) {
  event(kKeyN, true);
  event(kKeyN, false);
  event(kKeyN, true); // and held
  EXPECT_TRUE(framePresses(kKeyN));
  EXPECT_FALSE(framePresses(kKeyN)); // up between the two presses
  EXPECT_TRUE(framePresses(kKeyN));
  EXPECT_FALSE(framePresses(kKeyN));
  EXPECT_TRUE(ImGui::GetIO().KeysDown[kKeyN]) << "still held";
  event(kKeyN, false);
  EXPECT_FALSE(framePresses(kKeyN));
  EXPECT_FALSE(ImGui::GetIO().KeysDown[kKeyN]);
}

TEST_F(KeyTapsTest, KeysOutsideTheTableAreIgnored) {
  taps_.keyEvent(-1, true);
  taps_.keyEvent(100000, true);
  EXPECT_FALSE(framePresses(kKeyN));
}

// Step keys take the presses queued behind the one shown at once: five
// taps between two slow frames are five steps in the first of them.
TEST_F(KeyTapsTest, QueuedPressesCanBeTakenAtOnce) {
  for (int k = 0; k < 5; ++k) {
    event(kKeyN, true);
    event(kKeyN, false);
  }
  ASSERT_TRUE(framePresses(kKeyN));
  EXPECT_EQ(taps_.takeQueued(kKeyN), 4);
  EXPECT_EQ(taps_.takeQueued(kKeyN), 0);
  int later = 0;
  for (int f = 0; f < 6; ++f)
    later += framePresses(kKeyN) ? 1 : 0;
  EXPECT_EQ(later, 0); // taken, not shown again
}

} // namespace
} // namespace vdt::ui
