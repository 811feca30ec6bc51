// The 2D triangle inspector in a headless ImGui context: it draws for a
// selected triangle and for none, typing an index selects that triangle (and
// an index past the last is clamped to it), and in the panel set it sits in
// the right-hand window. Its numbers are checked in test_plot_math.cpp.
#include "ui/panels/panel_inspector2.h"

#include "core/points/scenes.h"
#include "core/tri/delaunay2.h"
#include "headless_panels.h"
#include "ui/panels/panels2.h"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <memory>
#include <string>

namespace vdt::ui {
namespace {

SnapshotPtr2 diskSnapshot() {
  std::vector<glm::dvec2> pts;
  for (const auto& p : makeScene({"disk", 200, 1}))
    pts.push_back({p.x, p.y});
  return std::make_shared<const Snapshot2>(makeSnapshot2(delaunay2(pts).mesh, 0, 1.0));
}

class InspectorPanel2 : public HeadlessPanels {
protected:
  void SetUp() override {
    HeadlessPanels::SetUp();
    snapshot_ = diskSnapshot();
  }
  void drawFrame() override {
    ImGui::SetNextWindowPos(ImVec2(10.0f, 10.0f));
    ImGui::SetNextWindowSize(ImVec2(420.0f, 600.0f));
    ImGui::Begin("Inspector test");
    shown_ = drawInspectorPanel2(snapshot_.get(), view_, &field_);
    ImGui::End();
  }
  int vertexCount() { return ImGui::FindWindowByName("Inspector test")->DrawList->VtxBuffer.Size; }
  void type(const std::string& text) {
    // Near the field's left end: its right half holds the - and + buttons.
    // The field selects its text on focus, so typing replaces it.
    click(ImVec2(field_.min.x + 4.0f, field_.centre().y));
    for (char c : text)
      ImGui::GetIO().AddInputCharacter(static_cast<unsigned>(c));
    frame();
    frame();
  }

  SnapshotPtr2 snapshot_;
  ViewSettings2 view_;
  ItemRect field_;
  bool shown_ = false;
};

TEST_F(InspectorPanel2, DrawsForNoneAndForASelectedTriangle) {
  settle();
  ASSERT_TRUE(ImGui::GetDrawData()->Valid);
  EXPECT_FALSE(shown_);
  const int empty = vertexCount();
  view_.selectedTriangle = 5;
  settle();
  EXPECT_TRUE(shown_);
  EXPECT_GT(vertexCount(), 3 * empty) << "the tables add far more than the 'none selected' line";
  EXPECT_EQ(view_.selectedTriangle, 5);

  snapshot_.reset();
  settle();
  EXPECT_FALSE(shown_) << "no snapshot, nothing to inspect";
}

TEST_F(InspectorPanel2, TypingAnIndexSelectsIt) {
  settle();
  ASSERT_FALSE(field_.empty());
  type("42");
  EXPECT_EQ(view_.selectedTriangle, 42);
  EXPECT_TRUE(shown_);
  type("999999");
  EXPECT_EQ(view_.selectedTriangle, int(snapshot_->triangles.size()) - 1);
}

class InspectorInPanels2 : public HeadlessPanels {
protected:
  void drawFrame() override { drawPanels(in_, state_, commands_); }
  PanelInputs<2> in_;
  PanelState<2> state_;
  UiCommands2 commands_;
};

TEST_F(InspectorInPanels2, SitsInTheRightHandWindow) {
  in_.snapshot = diskSnapshot();
  in_.status.hasScene = true;
  state_.view.selectedTriangle = 3;
  settle();
  const ItemRect f = state_.inspectorFieldRect;
  ASSERT_FALSE(f.empty());
  const PanelRect details = state_.layout.details;
  EXPECT_GE(f.min.x, details.min.x);
  EXPECT_LE(f.max.x, details.max.x);
  EXPECT_EQ(state_.view.selectedTriangle, 3);
  EXPECT_TRUE(commands_.empty()) << "inspecting asks the app for nothing";
}

} // namespace
} // namespace vdt::ui
