// The 3D tet inspector: its numbers agree with the quality measures and the
// snapshot's own per-tet values, and its gradient with a finite difference
// of the tet energy; in a headless ImGui context it draws for a selected tet
// and for none, and typing an index selects that tet.
#include "ui/panels/panel_inspector3.h"

#include "core/points/scenes.h"
#include "core/tet/delaunay3.h"
#include "core/tet/quality3.h"
#include "headless_panels.h"
#include "optim/energy/tet_energy.h"
#include "optim/worker/worker3.h"
#include "ui/panels/panels3.h"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <cmath>
#include <numbers>

namespace vdt::ui {
namespace {

SnapshotPtr3 cubeSnapshot() {
  const TetComplex mesh = delaunay3(makeScene({"cube", 300, 1})).mesh;
  return std::make_shared<Snapshot3>(makeSnapshot3(mesh, 0, 1.0));
}

TEST(Inspector3, NumbersAgreeWithTheSnapshotAndTheQualityMeasures) {
  const SnapshotPtr3 s = cubeSnapshot();
  const TetMesh& m = *s->mesh;
  ASSERT_GT(m.tets.size(), 100u);
  EXPECT_FALSE(inspectTet(*s, -1).valid);
  EXPECT_FALSE(inspectTet(*s, int(m.tets.size())).valid);
  bool sawHull = false;
  for (std::size_t t = 0; t < m.tets.size(); t += 29) {
    const TetInspection r = inspectTet(*s, int(t));
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(r.tet, int(t));
    const auto& p = r.positions;
    const TetQuality q = tetQuality(p[0], p[1], p[2], p[3]);
    double sum = 0.0;
    for (std::size_t k = 0; k < 6; ++k) {
      EXPECT_NEAR(r.dihedralDeg[k], q.dihedralDeg[k], 1e-9) << "tet " << t << " edge " << k;
      sum += r.dihedralDeg[k];
    }
    for (double phi : r.phiDeg)
      sum += phi;
    // E = 4π²/3 − (π/3)·Σ of the 10 angles (SPEC §1.3).
    const double fromAngles = 4.0 * std::numbers::pi * std::numbers::pi / 3.0 -
                              std::numbers::pi / 3.0 * sum * std::numbers::pi / 180.0;
    EXPECT_NEAR(r.energy, fromAngles, 1e-9) << "tet " << t;
    EXPECT_NEAR(r.energyRatio, s->values->energyRatio[t], 1e-9);
    EXPECT_NEAR(r.radiusRatio, s->values->radiusRatio[t], 1e-12);
    EXPECT_NEAR(r.minSine, q.minSine, 1e-15);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(r.vertices[i], m.tets[t][i]);
      EXPECT_EQ(r.boundary[i], m.boundary[m.tets[t][i]] != 0);
      sawHull = sawHull || r.boundary[i];
      // The gradient against a central difference of the energy.
      for (int axis = 0; axis < 3; ++axis) {
        const double h = 1e-6;
        auto at = [&](double d) {
          auto q2 = p;
          q2[i][axis] += d;
          return tetEnergy(q2[0], q2[1], q2[2], q2[3]);
        };
        EXPECT_NEAR(r.gradient[i][axis], (at(h) - at(-h)) / (2.0 * h),
                    1e-5 * (1.0 + std::abs(r.gradient[i][axis])));
      }
    }
  }
  EXPECT_TRUE(sawHull) << "the sample reaches the hull";
}

class InspectorPanel3 : public HeadlessPanels {
protected:
  void SetUp() override {
    HeadlessPanels::SetUp();
    snapshot_ = cubeSnapshot();
  }
  void drawFrame() override {
    ImGui::SetNextWindowPos(ImVec2(10.0f, 10.0f));
    ImGui::SetNextWindowSize(ImVec2(420.0f, 600.0f));
    ImGui::Begin("Inspector test");
    shown_ = drawInspectorPanel3(snapshot_.get(), view_, &field_);
    ImGui::End();
  }
  int vertexCount() { return ImGui::FindWindowByName("Inspector test")->DrawList->VtxBuffer.Size; }

  SnapshotPtr3 snapshot_;
  ViewSettings3 view_;
  ItemRect field_;
  bool shown_ = false;
};

TEST_F(InspectorPanel3, DrawsForNoneAndForASelectedTet) {
  settle();
  ASSERT_TRUE(ImGui::GetDrawData()->Valid);
  EXPECT_FALSE(shown_);
  const int empty = vertexCount();
  view_.selectedTet = 7;
  settle();
  EXPECT_TRUE(shown_);
  EXPECT_GT(vertexCount(), 3 * empty) << "the tables add far more than the 'none selected' line";
  EXPECT_EQ(view_.selectedTet, 7);

  // Without a snapshot (before the first scene) nothing is shown.
  snapshot_.reset();
  settle();
  EXPECT_FALSE(shown_);
}

TEST_F(InspectorPanel3, TypingAnIndexSelectsIt) {
  settle();
  ASSERT_FALSE(field_.empty());
  ImGuiIO& io = ImGui::GetIO();
  click(field_.centre()); // the field selects its text on focus: typing replaces it
  for (char c : std::string("42"))
    io.AddInputCharacter(static_cast<unsigned>(c));
  frame();
  frame();
  EXPECT_EQ(view_.selectedTet, 42);
  EXPECT_TRUE(shown_);

  // An index past the last tet is clamped to it.
  click(field_.centre());
  for (char c : std::string("999999"))
    io.AddInputCharacter(static_cast<unsigned>(c));
  frame();
  frame();
  EXPECT_EQ(view_.selectedTet, int(snapshot_->mesh->tets.size()) - 1);
}

class InspectorInPanels3 : public HeadlessPanels {
protected:
  void drawFrame() override { drawPanels(in_, state_, commands_); }
  PanelInputs<3> in_;
  PanelState<3> state_;
  UiCommands3 commands_;
};

TEST_F(InspectorInPanels3, SitsInTheRightHandWindow) {
  in_.snapshot = cubeSnapshot();
  in_.status.hasScene = true;
  state_.view.selectedTet = 3;
  settle();
  const ItemRect f = state_.inspectorFieldRect;
  ASSERT_FALSE(f.empty());
  const PanelRect details = state_.layout.details;
  EXPECT_GE(f.min.x, details.min.x);
  EXPECT_LE(f.max.x, details.max.x);
  EXPECT_EQ(state_.view.selectedTet, 3);
  EXPECT_TRUE(commands_.empty()) << "inspecting asks the app for nothing";
}

} // namespace
} // namespace vdt::ui
