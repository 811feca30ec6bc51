// The inspector frame of both dimensions in a headless ImGui context: for
// the triangles of a 2D snapshot and the tets of a 3D one, it draws for a
// selected element and for none, typing an index selects that element (an
// index past the last is clamped to it), and in the panel set it sits in the
// right-hand window. The numbers it shows are checked in test_plot_math.cpp
// (triangles) and test_panel_inspector3.cpp (tets).
#include "headless_panels.h"
#include "panel_scenes.h"
#include "ui/panels/panel_inspector2.h"
#include "ui/panels/panel_inspector3.h"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <memory>
#include <string>

namespace vdt::ui {
namespace {

// The elements of one of panel_scenes.h's scenes, the dimension's inspector
// and the view setting that holds the selected index.
template <class SceneType, auto kDraw, auto kSelected> struct InspectedElements {
  using Scene = SceneType;
  static constexpr int kDim = Scene::kDim;
  static auto snapshot() { return Scene::inputs().snapshot; }
  template <class Snapshot, class View> static bool draw(const Snapshot* s, View& view, ItemRect* field) {
    return kDraw(s, view, field);
  }
  template <class View> static int& selected(View& view) { return view.*kSelected; }
};
using Triangles2 = InspectedElements<Disk2, drawInspectorPanel2, &ViewSettings2::selectedTriangle>;
using Tets3 = InspectedElements<Cube3, drawInspectorPanel3, &ViewSettings3::selectedTet>;

using Elements = ::testing::Types<Triangles2, Tets3>;

template <class Element> class InspectorPanel : public HeadlessPanels {
protected:
  void SetUp() override {
    HeadlessPanels::SetUp();
    snapshot_ = Element::snapshot();
  }
  void drawFrame() override {
    ImGui::SetNextWindowPos(ImVec2(10.0f, 10.0f));
    ImGui::SetNextWindowSize(ImVec2(420.0f, 600.0f));
    ImGui::Begin("Inspector test");
    shown_ = Element::draw(snapshot_.get(), view_, &field_);
    ImGui::End();
  }
  int vertexCount() { return ImGui::FindWindowByName("Inspector test")->DrawList->VtxBuffer.Size; }
  int& selected() { return Element::selected(view_); }
  void type(const std::string& text) {
    // Near the field's left end: its right end holds the - and + buttons.
    // The field selects its text on focus, so typing replaces it.
    click(ImVec2(field_.min.x + 4.0f, field_.centre().y));
    for (char c : text)
      ImGui::GetIO().AddInputCharacter(static_cast<unsigned>(c));
    frame();
    frame();
  }

  decltype(Element::snapshot()) snapshot_;
  typename PanelTypes<Element::kDim>::View view_;
  ItemRect field_;
  bool shown_ = false;
};
TYPED_TEST_SUITE(InspectorPanel, Elements);

TYPED_TEST(InspectorPanel, DrawsForNoneAndForASelectedElement) {
  this->settle();
  ASSERT_TRUE(ImGui::GetDrawData()->Valid);
  EXPECT_FALSE(this->shown_);
  const int empty = this->vertexCount();
  this->selected() = 7;
  this->settle();
  EXPECT_TRUE(this->shown_);
  EXPECT_GT(this->vertexCount(), 3 * empty) << "the tables add far more than the 'none selected' line";
  EXPECT_EQ(this->selected(), 7);

  // Without a snapshot (before the first scene) nothing is shown.
  this->snapshot_.reset();
  this->settle();
  EXPECT_FALSE(this->shown_);
}

TYPED_TEST(InspectorPanel, TypingAnIndexSelectsIt) {
  this->settle();
  ASSERT_FALSE(this->field_.empty());
  this->type("42");
  EXPECT_EQ(this->selected(), 42);
  EXPECT_TRUE(this->shown_);
  this->type("999999");
  EXPECT_EQ(this->selected(), TypeParam::Scene::elementCount(*this->snapshot_) - 1)
      << "clamped to the last element";
}

template <class Element> class InspectorInPanels : public HeadlessPanels {
protected:
  void drawFrame() override { drawPanels(in_, state_, commands_); }
  PanelInputs<Element::kDim> in_;
  PanelState<Element::kDim> state_;
  UiCommands<Element::kDim> commands_;
};
TYPED_TEST_SUITE(InspectorInPanels, Elements);

TYPED_TEST(InspectorInPanels, SitsInTheRightHandWindow) {
  this->in_ = TypeParam::Scene::inputs();
  TypeParam::selected(this->state_.view) = 3;
  this->settle();
  const ItemRect f = this->state_.inspectorFieldRect;
  ASSERT_FALSE(f.empty());
  const PanelRect details = this->state_.layout.details;
  EXPECT_GE(f.min.x, details.min.x);
  EXPECT_LE(f.max.x, details.max.x);
  EXPECT_EQ(TypeParam::selected(this->state_.view), 3);
  EXPECT_TRUE(this->commands_.empty()) << "inspecting asks the app for nothing";
}

} // namespace
} // namespace vdt::ui
