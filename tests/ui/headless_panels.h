#pragma once
// A gtest fixture for panels in a headless ImGui context (no GL backend):
// a 1280x800 display, a built font atlas (NewFrame asserts without one, no
// texture is uploaded) and simulated mouse and keyboard input. The 2D and
// the 3D panel tests derive from it and draw their panels in drawFrame().
#include "ui/widgets/panel_common.h"

#include <gtest/gtest.h>
#include <imgui.h>

namespace vdt::ui {

class HeadlessPanels : public ::testing::Test {
protected:
  void SetUp() override {
    context_ = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(1280.0f, 800.0f);
    io.DeltaTime = 1.0f / 60.0f;
    io.IniFilename = nullptr;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  }
  void TearDown() override { ImGui::DestroyContext(context_); }

  // The panels of one frame, between NewFrame and Render.
  virtual void drawFrame() = 0;

  ImDrawData* frame() {
    ImGui::NewFrame();
    drawFrame();
    ImGui::Render();
    return ImGui::GetDrawData();
  }
  void settle() {
    frame();
    frame();
  }
  // Move onto p, press, release: ImGui buttons fire on release.
  void click(ImVec2 p) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = p;
    frame();
    io.MouseDown[0] = true;
    frame();
    io.MouseDown[0] = false;
    frame();
  }
  void pressKey(int key, bool shift = false) {
    ImGuiIO& io = ImGui::GetIO();
    io.KeyShift = shift;
    io.KeysDown[key] = true;
    frame();
    io.KeysDown[key] = false;
    frame();
    io.KeyShift = false;
  }
  // Press on a slider's frame at `where` (0 left .. 1 right) and release.
  void dragSlider(const ItemRect& r, float where) {
    ASSERT_FALSE(r.empty());
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(r.min.x + where * (r.max.x - r.min.x), r.centre().y);
    frame();
    io.MouseDown[0] = true;
    frame();
    io.MousePos.x += 1.0f;
    frame();
    io.MouseDown[0] = false;
    frame();
  }

  ImGuiContext* context_ = nullptr;
};

} // namespace vdt::ui
