// The measure glossary: a statistics row whose label is in it explains
// itself when hovered; other rows show no tooltip.
#include "headless_panels.h"
#include "ui/widgets/measure_glossary.h"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <string>

namespace vdt::ui {
namespace {

class MeasureGlossary : public HeadlessPanels {
protected:
  void drawFrame() override {
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(400, 200));
    ImGui::Begin("stats");
    if (ImGui::BeginTable("##t", 2)) {
      tableRow("energy ratio", "0.84");
      explained_ = lastItemRect();
      tableRow("tets shown", "1037");
      plain_ = lastItemRect();
      ImGui::EndTable();
    }
    ImGui::End();
  }
  // A tooltip window is up this frame.
  static bool tooltipShown() {
    for (ImGuiWindow* w : GImGui->Windows)
      if ((w->Flags & ImGuiWindowFlags_Tooltip) && w->Active)
        return true;
    return false;
  }
  bool hoverShowsTooltip(const ItemRect& r) {
    ImGui::GetIO().MousePos = r.centre();
    for (int k = 0; k < 30; ++k) // past ImGui's hover delay
      frame();
    return tooltipShown();
  }
  ItemRect explained_, plain_;
};

TEST_F(MeasureGlossary, AGlossaryRowExplainsItselfAndAPlainRowDoesNot) {
  settle();
  EXPECT_TRUE(hoverShowsTooltip(explained_));
  EXPECT_FALSE(hoverShowsTooltip(plain_));
}

TEST(MeasureGlossaryTable, EveryStatisticMeasureHasOneSentence) {
  // The measures of both statistics panels and the inspectors' columns.
  for (const char* label : {"energy",
                            "energy ratio",
                            "min angle",
                            "max angle",
                            "min dihedral",
                            "max dihedral",
                            "angles 50-70 deg",
                            "min angle < 30 deg",
                            "rho in [0.9, 1.1]",
                            "min dihedral < 10 deg",
                            "min dihedral < 20 deg",
                            "interior slivers",
                            "Delaunay",
                            "faces not Delaunay",
                            "  2-3 / 3-2 / 4-4",
                            "dihedral (deg)",
                            "phi (deg)",
                            "dE/dp",
                            "Lambda(angle)",
                            "  energy change"}) {
    const char* tip = measureTip(label);
    ASSERT_NE(tip, nullptr) << label;
    EXPECT_GT(std::string(tip).size(), 20u) << label;
  }
  EXPECT_EQ(measureTip("tets shown"), nullptr);
}

} // namespace
} // namespace vdt::ui
