// What the panel set does the same in both dimensions, run for each in a
// headless ImGui context: it draws its three windows with a real snapshot
// and without one, the optimiser keys
// need a scene, Step vertex exists only in the thesis scheme (button and
// key), and the dimension choice regenerates in the other dimension. What
// only one dimension has is in test_panels2.cpp and test_panels3.cpp.
#include "headless_panels.h"
#include "panel_scenes.h"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

namespace vdt::ui {
namespace {

template <class Scene> class PanelSet : public HeadlessPanels {
protected:
  void SetUp() override {
    HeadlessPanels::SetUp();
    in_ = Scene::inputs();
  }
  void drawFrame() override { drawPanels(in_, state_, commands_); }

  PanelInputs<Scene::kDim> in_;
  PanelState<Scene::kDim> state_;
  UiCommands<Scene::kDim> commands_;
};
using Scenes = ::testing::Types<Disk2, Cube3>;
TYPED_TEST_SUITE(PanelSet, Scenes);

TYPED_TEST(PanelSet, RenderARealSnapshot) {
  this->frame();
  ImDrawData* d = this->frame();
  ASSERT_NE(d, nullptr);
  ASSERT_TRUE(d->Valid);
  EXPECT_GE(d->CmdListsCount, 3) << "Controls, Mesh and Plots windows";
  EXPECT_GT(d->TotalVtxCount, 1000);
  for (const char* name : {"Controls", "Mesh", "Plots"}) {
    ImGuiWindow* w = ImGui::FindWindowByName(name);
    ASSERT_NE(w, nullptr) << name;
    EXPECT_TRUE(w->Active) << name;
    EXPECT_GT(w->DrawList->VtxBuffer.Size, 0) << name;
  }
  EXPECT_TRUE(this->commands_.empty()) << "drawing alone asks for nothing";
  // The buttons the tests click were laid out inside the window.
  EXPECT_FALSE(this->state_.optimiser.stepRect.empty());
  EXPECT_FALSE(this->state_.optimiser.playPauseRect.empty());
  // The default layout leaves the mesh a large free area at 1280x800.
  const PanelRect m = this->state_.layout.mesh;
  EXPECT_GT(m.max.x - m.min.x, 600.0f);
  EXPECT_GT(m.max.y - m.min.y, 450.0f);
}

TYPED_TEST(PanelSet, NoSnapshotYet) {
  this->in_.snapshot = nullptr;
  this->in_.status = {};
  this->frame();
  ImDrawData* d = this->frame();
  ASSERT_TRUE(d->Valid);
  EXPECT_TRUE(this->commands_.empty());
}

TYPED_TEST(PanelSet, NoOptimiserKeysWithoutAScene) {
  this->in_.snapshot = nullptr;
  this->in_.status = {};
  this->settle();
  this->pressKey(KeyMap{}.playPause);
  this->pressKey(KeyMap{}.stepAlt);
  this->pressKey(KeyMap{}.reset);
  EXPECT_TRUE(this->commands_.empty());
}

TYPED_TEST(PanelSet, StepVertexOnlyInTheThesisScheme) {
  auto& state = this->state_;
  auto& commands = this->commands_;
  this->settle();
  EXPECT_TRUE(state.optimiser.stepVertexRect.empty()) << "the fast scheme has no vertex steps";
  this->pressKey(state.keys.stepVertex);
  EXPECT_EQ(commands.template count<StepVertex>(), 0u);

  state.optimiser.options.scheme = Scheme::Thesis;
  this->settle();
  ASSERT_FALSE(state.optimiser.stepVertexRect.empty());
  commands.clear();
  this->click(state.optimiser.stepVertexRect.centre());
  EXPECT_EQ(commands.template count<StepVertex>(), 1u);
  commands.clear();
  this->pressKey(state.keys.stepVertex);
  EXPECT_EQ(commands.template count<StepVertex>(), 1u);
}

TYPED_TEST(PanelSet, TheOtherDimensionRegeneratesInIt) {
  this->settle();
  ASSERT_FALSE(this->state_.scene.otherDimensionRect.empty());
  this->commands_.clear();
  this->click(this->state_.scene.otherDimensionRect.centre());
  ASSERT_EQ(this->commands_.template count<Regenerate>(), 1u);
  EXPECT_EQ(std::get<Regenerate>(this->commands_.list.back()).spec.domain, TypeParam::kOtherDimensionDomain);
}

// Lecture mode: Tab hides the three windows and gives the mesh the whole
// display (and fits the view to it); Tab again brings them back.
TYPED_TEST(PanelSet, TabHidesThePanelsAndTheMeshTakesTheWindow) {
  this->settle();
  this->commands_.clear();
  this->pressKey(this->state_.keys.hidePanels);
  EXPECT_TRUE(this->state_.panelsHidden);
  EXPECT_EQ(this->commands_.template count<FitView>(), 1u);
  this->settle();
  const PanelRect m = this->state_.layout.mesh;
  EXPECT_EQ(m.min.x, 0.0f);
  EXPECT_EQ(m.min.y, 0.0f);
  EXPECT_EQ(m.max.x, 1280.0f);
  EXPECT_EQ(m.max.y, 800.0f);
  for (const char* name : {"Controls", "Mesh", "Plots"}) {
    ImGuiWindow* w = ImGui::FindWindowByName(name);
    EXPECT_TRUE(w == nullptr || !w->Active) << name << " is still drawn";
  }
  // The run keys still work with the panels away.
  this->commands_.clear();
  this->pressKey(KeyMap{}.stepAlt);
  EXPECT_EQ(this->commands_.template count<Step>(), 1u);
  this->pressKey(this->state_.keys.hidePanels);
  this->settle();
  EXPECT_FALSE(this->state_.panelsHidden);
  EXPECT_GT(this->state_.layout.mesh.min.x, 0.0f);
  ASSERT_NE(ImGui::FindWindowByName("Controls"), nullptr);
  EXPECT_TRUE(ImGui::FindWindowByName("Controls")->Active);
}

TEST(PanelLayout, ALargerUiScaleWidensThePanelsWithinLimits) {
  const PanelLayout one = defaultLayout(ImVec2(1920, 1080), 1.0f);
  const PanelLayout big = defaultLayout(ImVec2(1920, 1080), 2.0f);
  EXPECT_GT(big.controls.max.x, one.controls.max.x);
  EXPECT_LE(big.controls.max.x, 0.4f * 1920.0f);
  EXPECT_GT(big.mesh.max.x - big.mesh.min.x, 0.0f) << "the mesh keeps an area";
}

} // namespace
} // namespace vdt::ui
