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

} // namespace
} // namespace vdt::ui
