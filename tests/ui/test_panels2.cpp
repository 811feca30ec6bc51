// The 2D panels in a headless ImGui context (no GL backend): they draw with a
// real snapshot, simulated clicks and key presses emit exactly the commands
// they stand for, and the run history follows iterations and resets. What
// both dimensions' panels do alike is in test_panels.cpp.
#include "headless_panels.h"
#include "optim/scheme/optimizer2.h"
#include "optim/worker/snapshot2.h"
#include "panel_scenes.h"
#include "ui/panels/panels2.h"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <cmath>
#include <memory>

namespace vdt::ui {
namespace {

class Panels2 : public HeadlessPanels {
protected:
  void SetUp() override {
    HeadlessPanels::SetUp();
    in_ = Disk2::inputs();
    energy0_ = in_.status.initial.energy;
  }
  void drawFrame() override { drawPanels(in_, state_, commands_); }

  double energy0_ = 0.0;
  PanelInputs2 in_;
  PanelState2 state_;
  UiCommands2 commands_;
};

TEST_F(Panels2, TheFirstFrameStartsTheRunHistory) {
  settle();
  EXPECT_EQ(state_.plots.run.iterations().size(), 1u);
  EXPECT_TRUE(state_.plots.run.hasInitial());
}

TEST_F(Panels2, ClickOnStepEmitsOneStep) {
  frame();
  frame();
  click(state_.optimiser.stepRect.centre());
  ASSERT_EQ(commands_.list.size(), 1u);
  const auto* step = std::get_if<Step>(&commands_.list[0]);
  ASSERT_NE(step, nullptr);
  EXPECT_EQ(step->n, 1);
}

TEST_F(Panels2, PlayThenPause) {
  frame();
  frame();
  click(state_.optimiser.playPauseRect.centre());
  in_.status.playing = true; // what the worker reports once it plays
  frame();
  click(state_.optimiser.playPauseRect.centre());
  ASSERT_EQ(commands_.list.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<Play>(commands_.list[0]));
  EXPECT_TRUE(std::holds_alternative<Pause>(commands_.list[1]));
}

TEST_F(Panels2, IterationsPerFrameSliderPacesPlay) {
  frame();
  frame();
  commands_.clear();
  dragSlider(state_.optimiser.perFrameRect, 0.5f);
  const int k = state_.optimiser.perFrame;
  EXPECT_GT(k, 0); // the item's rect includes the label, so the value is not simply half of 20
  ASSERT_GE(commands_.count<SetPace>(), 1u);
  EXPECT_EQ(std::get<SetPace>(commands_.list.back()).perFrame, k);
  commands_.clear();
  click(state_.optimiser.playPauseRect.centre());
  ASSERT_EQ(commands_.count<Play>(), 1u);
  EXPECT_EQ(std::get<Play>(commands_.list.front()).perFrame, k) << "Play carries the pace";
}

TEST_F(Panels2, ClickOnResetAndRegenerate) {
  frame();
  frame();
  click(state_.optimiser.resetRect.centre());
  state_.scene.spec = {"disk-ring", 500, 9};
  click(state_.scene.regenerateRect.centre());
  ASSERT_EQ(commands_.list.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<Reset>(commands_.list[0]));
  const auto* r = std::get_if<Regenerate>(&commands_.list[1]);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->spec.domain, "disk-ring");
  EXPECT_EQ(r->spec.n, 500u);
  EXPECT_EQ(r->spec.seed, 9u);
}

TEST_F(Panels2, KeysEmitTheSameCommands) {
  frame();
  frame();
  const KeyMap k;
  pressKey(k.playPause);
  ASSERT_EQ(commands_.list.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<Play>(commands_.list.back()));
  in_.status.playing = true;
  pressKey(k.playPause);
  ASSERT_EQ(commands_.list.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<Pause>(commands_.list.back()));
  in_.status.playing = false;

  pressKey(k.stepAlt); // N
  ASSERT_EQ(commands_.list.size(), 3u);
  ASSERT_TRUE(std::holds_alternative<Step>(commands_.list.back()));
  EXPECT_EQ(std::get<Step>(commands_.list.back()).n, 1);
  pressKey(k.step); // Right arrow
  ASSERT_EQ(commands_.list.size(), 4u);
  EXPECT_TRUE(std::holds_alternative<Step>(commands_.list.back()));

  pressKey(k.reset);
  ASSERT_EQ(commands_.list.size(), 5u);
  EXPECT_TRUE(std::holds_alternative<Reset>(commands_.list.back()));

  state_.exporting.scale = 2;
  state_.exporting.withPanels = false;
  pressKey(k.screenshot);
  ASSERT_EQ(commands_.list.size(), 6u);
  const auto* shot = std::get_if<Screenshot>(&commands_.list.back());
  ASSERT_NE(shot, nullptr);
  EXPECT_EQ(shot->scale, 2);
  EXPECT_FALSE(shot->withPanels);

  pressKey(k.fitView);
  ASSERT_EQ(commands_.list.size(), 7u);
  EXPECT_TRUE(std::holds_alternative<FitView>(commands_.list.back()));
}

TEST_F(Panels2, ShiftLeavesTheRunKeysAlone) {
  settle();
  // The 3D view turns Shift + arrows into orbit keys; the 2D one has none.
  pressKey(KeyMap{}.step, true);
  ASSERT_EQ(commands_.list.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<Step>(commands_.list[0]));
}

TEST_F(Panels2, ClickOnFitViewEmitsFitView) {
  settle();
  ASSERT_FALSE(state_.viewRects.fitRect.empty());
  click(state_.viewRects.fitRect.centre());
  ASSERT_EQ(commands_.list.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<FitView>(commands_.list[0]));
}

TEST_F(Panels2, TheDimensionsDefaults) {
  const PanelState2 fresh;
  EXPECT_EQ(fresh.scene.spec.domain, "disk");
  EXPECT_EQ(fresh.exporting.meshPath, "vdt_mesh.off");
  settle();
  EXPECT_FALSE(state_.exporting.screenshotRect.empty()) << "the 2D Export header starts open";
}

TEST_F(Panels2, KeyTableCanBeOverridden) {
  state_.keys.playPause = 300; // some other backend's code
  frame();
  frame();
  pressKey(32);
  EXPECT_TRUE(commands_.empty()) << "the old code no longer plays";
  pressKey(300);
  ASSERT_EQ(commands_.list.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<Play>(commands_.list[0]));
}

TEST_F(Panels2, KeysGoToATextFieldBeingEdited) {
  frame();
  frame();
  click(state_.scene.pathRect.centre()); // the file path field takes focus
  ASSERT_TRUE(ImGui::GetIO().WantCaptureKeyboard);
  pressKey(KeyMap{}.stepAlt);
  pressKey(KeyMap{}.playPause);
  EXPECT_TRUE(commands_.empty());
}

TEST_F(Panels2, HoverOverPlotsShowsATooltip) {
  frame();
  frame();
  const PanelRect p = state_.layout.plots;
  // The middle column is the angle histogram; its bars are around 40-80°.
  ImGui::GetIO().MousePos =
      ImVec2(p.min.x + 0.5f * (p.max.x - p.min.x), p.min.y + 0.6f * (p.max.y - p.min.y));
  frame();
  frame();
  ImGuiWindow* tooltip = ImGui::FindWindowByName("##Tooltip_00");
  ASSERT_NE(tooltip, nullptr);
  EXPECT_TRUE(tooltip->Active);
}

TEST_F(Panels2, RunHistoryFollowsIterationsAndResets) {
  Mesh2 mesh = diskMesh(200, 1);
  Optimizer2 opt(std::move(mesh), {});
  frame();
  std::vector<HistoryRow> history;
  std::vector<double> minAngles{state_.plots.run.current().angleMinDeg};
  for (int k = 0; k < 3; ++k) {
    const IterationRecord2 r = opt.iterate();
    history.push_back(historyRow(r));
    in_.snapshot = std::make_shared<const Snapshot2>(Snapshot2::of(opt.mesh(), r.iteration, r.energy, r));
    in_.status.iteration = r.iteration;
    in_.status.energy = r.energy;
    in_.history = history;
    frame();
    frame(); // the same snapshot again adds nothing
    minAngles.push_back(state_.plots.run.current().angleMinDeg);
  }
  EXPECT_EQ(state_.plots.run.iterations(), (std::vector<double>{0, 1, 2, 3}));
  EXPECT_EQ(state_.plots.run.minAngleDeg(), minAngles);
  EXPECT_TRUE(state_.plots.run.hasInitial());
  EXPECT_GE(state_.plots.run.minAngleDeg().back(), state_.plots.run.minAngleDeg().front() - 1e-9)
      << "the fast scheme improves a random disk's worst angle in its first iterations";

  // Reset: the worker publishes a new iteration-0 snapshot.
  in_.snapshot = std::make_shared<const Snapshot2>(Snapshot2::of(diskMesh(200, 1), 0, energy0_));
  in_.history = {};
  in_.status.iteration = 0;
  frame();
  EXPECT_EQ(state_.plots.run.iterations(), (std::vector<double>{0}));
  EXPECT_DOUBLE_EQ(state_.plots.run.minAngleDeg()[0], minAngles[0]);
}

TEST_F(Panels2, IterationZeroComesWithTheSnapshotWhenNoFrameShowedIt) {
  Mesh2 mesh = diskMesh(200, 1);
  const auto initial = std::make_shared<const Snapshot2>(Snapshot2::of(mesh, 0, energy0_));
  Optimizer2 opt(std::move(mesh), {});
  IterationRecord2 r;
  for (int k = 0; k < 5; ++k)
    r = opt.iterate();
  auto later = std::make_shared<Snapshot2>(Snapshot2::of(opt.mesh(), r.iteration, r.energy, r));
  later->initial = initial;
  RunHistoryView2 run;
  run.observe(later); // the first snapshot this view sees is iteration 5
  ASSERT_TRUE(run.hasInitial());
  EXPECT_EQ(run.initial().anglesDeg, computeMetrics2(*initial).anglesDeg);
  EXPECT_NE(run.initial().anglesDeg, run.current().anglesDeg);
}

class OptionSliders : public Panels2, public ::testing::WithParamInterface<float> {
protected:
  // Press on a slider at `where` (0 left .. 1 right), drag a little,
  // release; returns the options sent.
  Optimizer2Options drag(ItemRect OptimiserPanelState<Optimizer2Options>::*slider, float where) {
    frame();
    frame();
    ImGuiIO& io = ImGui::GetIO();
    const ItemRect r = state_.optimiser.*slider;
    EXPECT_FALSE(r.empty());
    io.MousePos = ImVec2(r.min.x + where * (r.max.x - r.min.x), r.centre().y);
    frame();
    io.MouseDown[0] = true;
    frame();
    io.MousePos.x += 3.0f;
    frame();
    EXPECT_TRUE(commands_.empty()) << "nothing is sent while dragging (it would rebuild the optimiser)";
    io.MouseDown[0] = false;
    frame();
    EXPECT_EQ(commands_.list.size(), 1u);
    const auto* set = commands_.list.empty() ? nullptr : std::get_if<SetOptions2>(&commands_.list[0]);
    EXPECT_NE(set, nullptr);
    return set ? set->options : Optimizer2Options{};
  }
};

TEST_P(OptionSliders, ToleranceIsSentOnRelease) {
  state_.optimiser.options.threads = 3;
  const Optimizer2Options o = drag(&OptimiserPanelState<Optimizer2Options>::tolRect, GetParam());
  EXPECT_GE(o.tol, 1e-16);
  EXPECT_LE(o.tol, 1e-2);
  EXPECT_EQ(o.threads, 3) << "the whole options travel, not just the edited field";
  EXPECT_EQ(o.tol, state_.optimiser.options.tol);
}

TEST_P(OptionSliders, StepStaysInItsRangeOnALogScale) {
  for (Scheme scheme : {Scheme::Thesis, Scheme::Fast}) {
    SCOPED_TRACE(scheme == Scheme::Thesis ? "thesis" : "fast");
    commands_.clear();
    state_.optimiser.options.scheme = scheme;
    state_.optimiser.options.step = 0.0;
    const Optimizer2Options o = drag(&OptimiserPanelState<Optimizer2Options>::stepSliderRect, GetParam());
    const double lo = scheme == Scheme::Thesis ? 1e-6 : 1e-3, hi = scheme == Scheme::Thesis ? 1e-1 : 1.0;
    EXPECT_GE(o.step, lo);
    EXPECT_LE(o.step, hi);
    // Log scale: the position along the slider is the position in log10(ε).
    const double t = (std::log10(o.step) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
    EXPECT_NEAR(t, double(GetParam()), 0.08);
  }
}

INSTANTIATE_TEST_SUITE_P(Positions, OptionSliders, ::testing::Values(0.2f, 0.5f, 0.8f));

} // namespace
} // namespace vdt::ui
