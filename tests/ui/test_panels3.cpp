// The 3D panels in a headless ImGui context (no GL backend): they draw with
// a real snapshot, and simulated clicks and key presses emit exactly the
// commands they stand for or change the view settings they name. What both
// dimensions' panels do alike is in test_panels.cpp.
#include "core/tet/quality3.h"
#include "headless_panels.h"
#include "optim/worker/worker3.h"
#include "panel_scenes.h"
#include "ui/panels/panels3.h"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

namespace vdt::ui {
namespace {

class Panels3 : public HeadlessPanels {
protected:
  void SetUp() override {
    HeadlessPanels::SetUp();
    in_ = Cube3::inputs();
  }
  void drawFrame() override { drawPanels(in_, state_, commands_); }

  PanelInputs3 in_;
  PanelState3 state_;
  UiCommands3 commands_;
};

TEST_F(Panels3, TheViewControlsAreLaidOut) {
  settle();
  EXPECT_FALSE(state_.viewRects.sliceRect.empty());
  EXPECT_FALSE(state_.viewRects.thresholdSliderRect.empty());
}

// At the default window size the run buttons fit the controls panel: a
// button that would be clipped at its right edge goes to the next row.
TEST_F(Panels3, TheRunButtonsFitThePanelsWidth) {
  settle();
  const float right = state_.layout.controls.max.x - ImGui::GetStyle().WindowPadding.x;
  for (const ItemRect& r :
       {state_.optimiser.playPauseRect, state_.optimiser.stepRect, state_.optimiser.resetRect}) {
    ASSERT_FALSE(r.empty());
    EXPECT_GE(r.min.x, state_.layout.controls.min.x);
    EXPECT_LE(r.max.x, right);
  }
}

TEST_F(Panels3, ButtonsEmitTheirCommands) {
  settle();
  click(state_.optimiser.stepRect.centre());
  click(state_.optimiser.playPauseRect.centre());
  in_.status.playing = true;
  frame();
  click(state_.optimiser.playPauseRect.centre());
  click(state_.optimiser.resetRect.centre());
  state_.scene.spec = {"cube-shell", 777, 5};
  click(state_.scene.regenerateRect.centre());
  click(state_.viewRects.fitRect.centre());
  click(state_.viewRects.resetViewRect.centre());
  ASSERT_EQ(commands_.list.size(), 7u);
  ASSERT_TRUE(std::holds_alternative<Step>(commands_.list[0]));
  EXPECT_EQ(std::get<Step>(commands_.list[0]).n, 1);
  EXPECT_TRUE(std::holds_alternative<Play>(commands_.list[1]));
  EXPECT_TRUE(std::holds_alternative<Pause>(commands_.list[2]));
  EXPECT_TRUE(std::holds_alternative<Reset>(commands_.list[3]));
  const auto* r = std::get_if<Regenerate>(&commands_.list[4]);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->spec.domain, "cube-shell");
  EXPECT_EQ(r->spec.n, 777u);
  EXPECT_EQ(r->spec.seed, 5u);
  EXPECT_TRUE(std::holds_alternative<FitView>(commands_.list[5]));
  EXPECT_TRUE(std::holds_alternative<ResetView3>(commands_.list[6]));
}

TEST_F(Panels3, ViewControlsChangeTheSettings) {
  settle();
  ASSERT_TRUE(state_.view.slice);
  click(state_.viewRects.sliceRect.centre());
  EXPECT_FALSE(state_.view.slice);
  click(state_.viewRects.sliceRect.centre());
  EXPECT_TRUE(state_.view.slice);

  ASSERT_FALSE(state_.view.filter);
  click(state_.viewRects.filterRect.centre());
  EXPECT_TRUE(state_.view.filter);
  frame();
  // The threshold is in the quantity's units: min dihedral runs to the regular tet's.
  dragSlider(state_.viewRects.thresholdSliderRect, 0.25f);
  EXPECT_NEAR(state_.view.threshold(), 0.25 * kRegularTetDihedralDeg, 2.0);
  state_.view.colourBy = ColourBy3::EnergyRatio;
  settle();
  EXPECT_FLOAT_EQ(state_.view.threshold(), 0.5f) << "each quantity keeps its own threshold";
  dragSlider(state_.viewRects.thresholdSliderRect, 0.8f);
  EXPECT_NEAR(state_.view.threshold(), 0.8, 0.03);

  // Shrink runs from 0.3 to 1 (full size).
  dragSlider(state_.viewRects.shrinkSliderRect, 0.98f);
  EXPECT_NEAR(state_.view.shrink, 0.3f + 0.98f * 0.7f, 0.02f);
  dragSlider(state_.viewRects.sliceSliderRect, 0.3f);
  EXPECT_NEAR(state_.view.slicePosition, 0.3f, 0.03f);
  EXPECT_TRUE(commands_.empty()) << "view settings are read by the app, not sent";
}

TEST_F(Panels3, TheDimensionsDefaults) {
  const PanelState3 fresh;
  EXPECT_EQ(fresh.scene.spec.domain, "cube");
  EXPECT_EQ(fresh.scene.spec.n, 1000u);
  EXPECT_EQ(fresh.exporting.meshPath, "vdt_mesh.mesh");
  settle();
  EXPECT_TRUE(state_.exporting.screenshotRect.empty()) << "the 3D Export header starts closed";
  EXPECT_FALSE(state_.scene.regenerateRect.empty());
}

TEST_F(Panels3, KeysGoToATextFieldBeingEdited) {
  settle();
  click(state_.scene.pathRect.centre());
  ASSERT_TRUE(ImGui::GetIO().WantCaptureKeyboard);
  const KeyMap3 k;
  pressKey(k.playPause);
  pressKey(k.left, true);
  const bool wire = state_.view.wireframe;
  pressKey(k.wireframe);
  EXPECT_TRUE(commands_.empty());
  EXPECT_EQ(state_.view.wireframe, wire);
}

TEST_F(Panels3, StepSliderSendsOptionsOnRelease) {
  settle();
  dragSlider(state_.optimiser.stepSliderRect, 0.5f);
  ASSERT_EQ(commands_.list.size(), 1u);
  const auto* set = std::get_if<SetOptions3>(&commands_.list[0]);
  ASSERT_NE(set, nullptr);
  // Fast scheme: a log slider over [1e-3, 1], so the middle is about 10^-1.5.
  EXPECT_NEAR(std::log10(set->options.step), -1.5, 0.15);
  EXPECT_EQ(set->options.step, state_.optimiser.options.step);
}

TEST_F(Panels3, KeysAsIn2DPlusWireframeSliceAndOrbit) {
  settle();
  const KeyMap3 k;
  pressKey(k.playPause);
  in_.status.playing = true;
  pressKey(k.playPause);
  in_.status.playing = false;
  pressKey(k.stepAlt);
  pressKey(k.step);
  pressKey(k.reset);
  pressKey(k.screenshot);
  pressKey(k.fitView);
  ASSERT_EQ(commands_.list.size(), 7u);
  EXPECT_TRUE(std::holds_alternative<Play>(commands_.list[0]));
  EXPECT_TRUE(std::holds_alternative<Pause>(commands_.list[1]));
  EXPECT_TRUE(std::holds_alternative<Step>(commands_.list[2]));
  EXPECT_TRUE(std::holds_alternative<Step>(commands_.list[3]));
  EXPECT_TRUE(std::holds_alternative<Reset>(commands_.list[4]));
  EXPECT_TRUE(std::holds_alternative<Screenshot>(commands_.list[5]));
  EXPECT_TRUE(std::holds_alternative<FitView>(commands_.list[6]));

  const bool wire = state_.view.wireframe, slice = state_.view.slice;
  pressKey(k.wireframe);
  EXPECT_EQ(state_.view.wireframe, !wire);
  pressKey(k.slice);
  EXPECT_EQ(state_.view.slice, !slice);
  EXPECT_EQ(commands_.list.size(), 7u);

  // Shift + arrows orbit; Shift + Right does not step.
  commands_.clear();
  pressKey(k.left, true);
  pressKey(k.right, true);
  pressKey(k.up, true);
  pressKey(k.down, true);
  ASSERT_EQ(commands_.list.size(), 4u);
  EXPECT_EQ(commands_.count<Orbit3>(), 4u);
  EXPECT_EQ(commands_.count<Step>(), 0u);
  const auto& a = std::get<Orbit3>(commands_.list[0]);
  const auto& b = std::get<Orbit3>(commands_.list[1]);
  EXPECT_EQ(a.yawDeg, -b.yawDeg);
  EXPECT_NE(a.yawDeg, 0.0);
  EXPECT_NE(std::get<Orbit3>(commands_.list[2]).pitchDeg, 0.0);
}

TEST_F(Panels3, HoverOverTheHistogramShowsATooltip) {
  settle();
  const PanelRect p = state_.layout.plots;
  // The right column is the dihedral histogram; a random cube's angles
  // cover most of [0°, 180°].
  ImGui::GetIO().MousePos =
      ImVec2(p.min.x + 0.8f * (p.max.x - p.min.x), p.min.y + 0.6f * (p.max.y - p.min.y));
  settle();
  ImGuiWindow* tooltip = ImGui::FindWindowByName("##Tooltip_00");
  ASSERT_NE(tooltip, nullptr);
  EXPECT_TRUE(tooltip->Active);
}

TEST(Panels3Pieces, ColourValuesPickTheNamedArray) {
  TetValues3 v;
  v.minDihedralDeg = {1.0};
  v.energyRatio = {2.0};
  v.radiusRatio = {3.0};
  EXPECT_EQ(colourValues3(v, ColourBy3::MinDihedral)[0], 1.0);
  EXPECT_EQ(colourValues3(v, ColourBy3::EnergyRatio)[0], 2.0);
  EXPECT_EQ(colourValues3(v, ColourBy3::RadiusRatio)[0], 3.0);
  EXPECT_EQ(colourByMax3(ColourBy3::MinDihedral), kRegularTetDihedralDeg);
  EXPECT_EQ(colourByMax3(ColourBy3::RadiusRatio), 1.0);
}

} // namespace
} // namespace vdt::ui
