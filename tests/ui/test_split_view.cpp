// The split view's panels and plots: D and the optimiser panel's checkbox
// turn it on and off, and with a second run beside the first the plots hold
// both runs' curves (one point per iteration and iteration 0, named by their
// energies) and the histograms both runs' angles, each counted in full.
// The runs are real: two optimisers of different energies on one scene.
#include "headless_panels.h"
#include "optim/scheme/optimizer2.h"
#include "optim/scheme/optimizer3.h"
#include "optim/worker/snapshot2.h"
#include "optim/worker/snapshot3.h"
#include "panel_scenes.h"
#include "ui/panels/panel_plots.h"
#include "ui/panels/panel_plots2.h"
#include "ui/panels/panel_plots3.h"
#include "ui/panels/panel_statistics.h"
#include "ui/panels/panel_statistics2.h"

#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

namespace vdt::ui {
namespace {

std::size_t total(const std::vector<std::size_t>& counts) {
  return std::accumulate(counts.begin(), counts.end(), std::size_t(0));
}

// One run of `energy` on the scene, K iterations, as the worker records it:
// the status, the history rows and the newest snapshot.
template <class Optimizer, class Snapshot, class Mesh, class Options> struct Run {
  WorkerStatus status;
  std::vector<HistoryRow> history;
  std::shared_ptr<const Snapshot> snapshot;

  Run(const Mesh& scene, Energy energy, int k, double initialEnergy) {
    Options options;
    options.energy = energy;
    Optimizer opt(scene, options);
    status.hasScene = true;
    status.initial.energy = initialEnergy;
    snapshot = std::make_shared<const Snapshot>(Snapshot::of(scene, 0, initialEnergy));
    status.initial.minAngleDeg = Snapshot::historyRow({}, scene, nullptr).minAngleDeg;
    for (int i = 0; i < k; ++i) {
      const auto r = opt.iterate();
      history.push_back(Snapshot::historyRow(r, opt.mesh(), snapshot.get()));
      snapshot = std::make_shared<const Snapshot>(Snapshot::of(opt.mesh(), r.iteration, r.energy, r));
    }
    status.iteration = k;
    status.energy = snapshot->energy;
  }
};
using Run2 = Run<Optimizer2, Snapshot2, Mesh2, Optimizer2Options>;
using Run3 = Run<Optimizer3, Snapshot3, TetComplex, Optimizer3Options>;

constexpr int kIterations = 6;

TEST(SplitPlots, BothRunsCurvesHaveOnePointPerIterationAndIterationZero) {
  const Mesh2 scene = diskMesh(300, 1);
  const double e0 = evaluate2(scene).energy;
  const Run2 hyperbolic(scene, Energy::Hyperbolic, kIterations, e0), odt(scene, Energy::Odt, kIterations, e0);
  const BesideRun beside{&odt.status, odt.history, "hyperbolic", "odt"};

  CurveData data;
  const LinePlot energy = energyCurves(hyperbolic.status, hyperbolic.history, false, nullptr, &beside, data);
  ASSERT_EQ(energy.series.size(), 2u);
  EXPECT_EQ(energy.series[0].label, "hyperbolic");
  EXPECT_EQ(energy.series[1].label, "odt");
  for (const PlotSeries& s : energy.series) {
    ASSERT_EQ(s.x.size(), std::size_t(kIterations + 1)) << s.label;
    ASSERT_EQ(s.y.size(), std::size_t(kIterations + 1)) << s.label;
    EXPECT_EQ(s.x.front(), 0.0);
    EXPECT_EQ(s.x.back(), double(kIterations));
    EXPECT_EQ(s.y.front(), e0) << "both runs start from the same scene";
  }
  EXPECT_EQ(energy.series[0].y.back(), hyperbolic.snapshot->energy);
  EXPECT_EQ(energy.series[1].y.back(), odt.snapshot->energy);
  EXPECT_NE(energy.series[0].y.back(), energy.series[1].y.back()) << "two energies, two runs";

  CurveData angles;
  const LinePlot minAngle = minAngleCurves(hyperbolic.status, hyperbolic.history, false, "min angle (deg)",
                                           "min angle", {}, &beside, angles);
  ASSERT_EQ(minAngle.series.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const Run2& run = i == 0 ? hyperbolic : odt;
    ASSERT_EQ(minAngle.series[i].y.size(), std::size_t(kIterations + 1));
    for (int k = 0; k < kIterations; ++k)
      EXPECT_EQ(minAngle.series[i].y[std::size_t(k + 1)], run.history[std::size_t(k)].minAngleDeg);
  }

  // Without a run beside: the one curve, as before the split view.
  CurveData single;
  EXPECT_EQ(
      energyCurves(hyperbolic.status, hyperbolic.history, false, nullptr, nullptr, single).series.size(), 1u);
}

TEST(SplitPlots, TheOverlaidAngleHistogramsCountEveryAngleOfEachMesh) {
  const Mesh2 scene = diskMesh(300, 1);
  const double e0 = evaluate2(scene).energy;
  const Run2 hyperbolic(scene, Energy::Hyperbolic, kIterations, e0), cvt(scene, Energy::Cvt, kIterations, e0);
  RunHistoryView2 first, second;
  first.observe(hyperbolic.snapshot);
  second.observe(cvt.snapshot);
  const BesideRun beside{&cvt.status, cvt.history, "hyperbolic", "cvt"};
  HistogramPanelState2 state;
  const Histogram h = angleHistogram2(first, state, Beside2{&beside, &second});
  EXPECT_EQ(total(h.counts), 3 * hyperbolic.snapshot->triangles.size());
  EXPECT_EQ(total(h.overlay), 3 * cvt.snapshot->triangles.size());
  EXPECT_NE(h.counts, h.overlay) << "the outline is the other run's, not a copy of the bars";
  EXPECT_EQ(h.label, "hyperbolic");
  EXPECT_EQ(h.overlayLabel, "cvt");

  // Alone, the outline is iteration 0 again.
  HistogramPanelState2 alone;
  const Histogram single = angleHistogram2(first, alone);
  EXPECT_EQ(single.counts, h.counts);
  EXPECT_NE(single.overlay, h.overlay);
}

TEST(SplitPlots, TheOverlaidDihedralHistogramsCountEveryDihedralOfEachMesh) {
  const TetComplex scene = delaunay3(makeScene({"cube", 300, 1})).mesh;
  const Run3 hyperbolic(scene, Energy::Hyperbolic, 3, 100.0), odt(scene, Energy::Odt, 3, 100.0);
  const BesideRun beside{&odt.status, odt.history, "hyperbolic", "odt"};
  for (int bin : {1, 5}) {
    PlotsState3 state;
    state.binDeg = bin;
    const Histogram h =
        dihedralHistogram3(hyperbolic.snapshot.get(), state, Beside3{&beside, odt.snapshot.get()});
    EXPECT_EQ(total(h.counts), 6 * hyperbolic.snapshot->mesh->tets.size()) << bin;
    EXPECT_EQ(total(h.overlay), 6 * odt.snapshot->mesh->tets.size()) << bin;
    EXPECT_EQ(h.overlayLabel, "odt");
  }
}

class SplitPanels : public HeadlessPanels {
protected:
  void SetUp() override {
    HeadlessPanels::SetUp();
    in_ = Disk2::inputs();
  }
  void drawFrame() override { drawPanels(in_, state_, commands_); }

  PanelInputs2 in_;
  PanelState2 state_;
  UiCommands2 commands_;
};

TEST_F(SplitPanels, DAndTheCheckboxTurnTheSplitViewOnAndOff) {
  settle();
  pressKey(KeyMap{}.split);
  ASSERT_EQ(commands_.list.size(), 1u);
  const auto* on = std::get_if<SetSplit>(&commands_.list.back());
  ASSERT_NE(on, nullptr);
  EXPECT_TRUE(on->on);
  EXPECT_EQ(on->energy, Energy::Odt);
  pressKey(KeyMap{}.split);
  ASSERT_EQ(commands_.list.size(), 2u);
  EXPECT_FALSE(std::get<SetSplit>(commands_.list.back()).on);

  ASSERT_FALSE(state_.optimiser.splitRect.empty());
  click(state_.optimiser.splitRect.centre());
  ASSERT_EQ(commands_.list.size(), 3u);
  EXPECT_TRUE(std::get<SetSplit>(commands_.list.back()).on);
  EXPECT_TRUE(state_.optimiser.split);
}

TEST_F(SplitPanels, ThePanelsDrawASecondRunAndMeasureItsSnapshots) {
  const Mesh2 scene = diskMesh(200, 1);
  const Run2 odt(scene, Energy::Odt, 3, in_.status.initial.energy);
  SplitInputs<2> split{odt.snapshot, odt.status, odt.history, Energy::Hyperbolic, Energy::Odt};
  in_.split = &split;
  settle();
  EXPECT_TRUE(commands_.empty()) << "drawing alone asks for nothing";
  EXPECT_EQ(state_.plots.besideRun.current().anglesDeg.size(), 3 * odt.snapshot->triangles.size());
  in_.split = nullptr;
  frame();
  EXPECT_TRUE(state_.plots.besideRun.iterations().empty()) << "off, the second run is forgotten";
}

// The statistics of a split view read across: one column per run, each
// with its own run's figures, units moved to the labels so that the narrow
// columns hold the numbers; a row one run lacks is "-" in its column.
TEST(SplitStatistics, EachRunHasAColumnOfItsOwnFigures) {
  const Mesh2 scene = diskMesh(200, 1);
  const double e0 = evaluate2(scene).energy;
  const Run2 hyperbolic(scene, Energy::Hyperbolic, 2, e0), odt(scene, Energy::Odt, 2, e0);
  RunHistoryView2 first, second;
  first.observe(hyperbolic.snapshot);
  second.observe(odt.snapshot);
  const StatisticsRows a = statisticsRows2(*hyperbolic.snapshot, first.current(), hyperbolic.history);
  StatisticsRows b = statisticsRows2(*odt.snapshot, second.current(), odt.history);
  b.push_back({"vertex step", "vertex 7 (1 done)", {}}); // a row the first run lacks
  const std::array<StatisticsColumn, 2> columns{{{"hyperbolic", &a}, {"odt", &b}}};
  const std::vector<StatisticsTableRow> table = statisticsTable(columns);
  auto rowOf = [&](const std::string& key) {
    const auto it = std::find_if(table.begin(), table.end(), [&](const auto& r) { return r.key == key; });
    EXPECT_NE(it, table.end()) << key;
    return it == table.end() ? StatisticsTableRow{} : *it;
  };
  auto text = [](const char* fmt, double x) {
    char s[32];
    std::snprintf(s, sizeof s, fmt, x);
    return std::string(s);
  };
  const StatisticsTableRow energy = rowOf("energy");
  ASSERT_EQ(energy.cells.size(), 2u);
  EXPECT_EQ(energy.cells[0], text("%.8g", hyperbolic.snapshot->energy));
  EXPECT_EQ(energy.cells[1], text("%.8g", odt.snapshot->energy));
  EXPECT_NE(energy.cells[0], energy.cells[1]);
  const StatisticsTableRow minAngle = rowOf("min angle");
  EXPECT_EQ(minAngle.label, "min angle (deg)");
  EXPECT_EQ(minAngle.cells[1], text("%.3f", second.current().angleMinDeg));
  const StatisticsTableRow step = rowOf("vertex step");
  EXPECT_EQ(step.cells, (std::vector<std::string>{"-", "vertex 7 (1 done)"}));
  EXPECT_EQ(table.back().key, "vertex step") << "after the first run's rows";

  // Alone, the unit follows the value; a run with no snapshot says why.
  const std::array<StatisticsColumn, 1> alone{{{nullptr, &a}}};
  const std::vector<StatisticsTableRow> single = statisticsTable(alone);
  const auto angle =
      std::find_if(single.begin(), single.end(), [](const auto& r) { return r.key == "min angle"; });
  ASSERT_NE(angle, single.end());
  EXPECT_EQ(angle->label, "min angle");
  EXPECT_EQ(angle->cells, (std::vector<std::string>{text("%.3f", first.current().angleMinDeg) + " deg"}));
  const std::array<StatisticsColumn, 2> building{
      {{"hyperbolic", &a}, {"odt", nullptr, "building the scene..."}}};
  const StatisticsTableRow iteration = statisticsTable(building)[0];
  EXPECT_EQ(iteration.cells, (std::vector<std::string>{"2", "building the scene..."}));
}

} // namespace
} // namespace vdt::ui
