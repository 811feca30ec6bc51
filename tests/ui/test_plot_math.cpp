// The arithmetic under the panels: nice ticks, binning, cross ratios from a
// snapshot's triangles (SPEC §1.2), the quality figures against the quality
// report of optim/evaluate2, the inspector's numbers, the energy and
// minimum-angle series, merged histogram bins.
#include "core/points/scenes.h"
#include "core/tri/delaunay2.h"
#include "core/tri/quality2.h"
#include "optim/energy/triangle_energy.h"
#include "optim/report/evaluate2.h"
#include "optim/worker/snapshot2.h"
#include "panel_scenes.h"
#include "ui/panels/panel_plots.h"
#include "ui/panels/panel_statistics.h"
#include "ui/panels/snapshot_metrics2.h"
#include "ui/widgets/plot_widget.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <numeric>
#include <random>

namespace vdt::ui {
namespace {

double mantissa(double step) {
  return step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
}

TEST(NiceTicks, StepsAreOneTwoFiveAndCoverTheRange) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> exponent(-8.0, 8.0), unit(-1.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const double scale = std::pow(10.0, exponent(rng));
    double lo = unit(rng) * scale, hi = unit(rng) * scale;
    if (lo > hi)
      std::swap(lo, hi);
    if (hi - lo < 1e-6 * scale)
      continue;
    const int target = 2 + trial % 8;
    const NiceTicks t = niceTicks(lo, hi, target);
    SCOPED_TRACE(testing::Message() << "[" << lo << ", " << hi << "] target " << target);
    const double m = mantissa(t.step);
    EXPECT_TRUE(std::abs(m - 1.0) < 1e-9 || std::abs(m - 2.0) < 1e-9 || std::abs(m - 5.0) < 1e-9) << m;
    ASSERT_FALSE(t.values.empty());
    const double slack = 1e-9 * t.step;
    EXPECT_GE(t.values.front(), lo - slack);
    EXPECT_LE(t.values.back(), hi + slack);
    EXPECT_LT(t.values.front() - lo, t.step + slack);
    EXPECT_LT(hi - t.values.back(), t.step + slack);
    for (std::size_t i = 1; i < t.values.size(); ++i)
      EXPECT_NEAR(t.values[i] - t.values[i - 1], t.step, 1e-9 * t.step);
    // The widened range covers [lo, hi] by less than a step on each side.
    EXPECT_LE(t.lo, lo + slack);
    EXPECT_GE(t.hi, hi - slack);
    EXPECT_LT(lo - t.lo, t.step + slack);
    EXPECT_LT(t.hi - hi, t.step + slack);
    // About as many ticks as asked: a 1-2-5 step is within 2.5x of the raw one.
    EXPECT_GE(double(t.values.size()), double(target) / 2.5 - 1.0);
    EXPECT_LE(double(t.values.size()), double(target) * 2.5 + 1.0);
  }
}

TEST(NiceTicks, KnownRangesAndLabels) {
  const NiceTicks a = niceTicks(0.0, 1.0, 5);
  EXPECT_DOUBLE_EQ(a.step, 0.2);
  ASSERT_EQ(a.values.size(), 6u);
  EXPECT_EQ(a.decimals, 1);
  EXPECT_EQ(formatTick(a.values[3], a.decimals), "0.6");
  const NiceTicks b = niceTicks(0.0, 180.0, 6);
  EXPECT_DOUBLE_EQ(b.step, 20.0);
  EXPECT_EQ(b.values.front(), 0.0);
  EXPECT_EQ(b.values.back(), 180.0);
  EXPECT_EQ(b.decimals, 0);
  const NiceTicks c = niceTicks(-0.3, 0.7, 5);
  EXPECT_DOUBLE_EQ(c.step, 0.2);
  EXPECT_DOUBLE_EQ(c.lo, -0.4);
  EXPECT_DOUBLE_EQ(c.hi, 0.8);
  EXPECT_EQ(formatTick(c.values[1], c.decimals), "0.0");  // not "-0.0"
  const NiceTicks d = niceTicks(1833.3327, 1833.3327, 5); // one value: widened, still ticks
  EXPECT_GT(d.step, 0.0);
  EXPECT_FALSE(d.values.empty());
  EXPECT_LE(d.lo, 1833.3327);
  EXPECT_GE(d.hi, 1833.3327);
  const NiceTicks e = niceTicks(1012.41, 1012.47, 4); // a converging energy
  EXPECT_DOUBLE_EQ(e.step, 0.02);
  EXPECT_EQ(formatTick(e.values.front(), e.decimals), "1012.42");
}

TEST(WholeTicks, IterationAxesHaveWholeTicksFromTheFirstIteration) {
  const NiceTicks lone = wholeTicks(0.0, 0.0, 5); // iteration 0 alone
  EXPECT_EQ(lone.lo, 0.0);
  EXPECT_EQ(lone.hi, 1.0);
  EXPECT_EQ(lone.values, (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(lone.decimals, 0);
  for (const double hi : {1.0, 2.0, 3.0, 7.0, 13.0, 104.0, 999.0})
    for (const int target : {2, 5, 10}) {
      const NiceTicks t = wholeTicks(0.0, hi, target);
      EXPECT_GE(t.step, 1.0) << hi << " " << target;
      for (const double v : t.values)
        EXPECT_EQ(v, std::round(v)) << hi << " " << target;
      EXPECT_LE(t.lo, 0.0);
      EXPECT_GE(t.hi, hi);
      EXPECT_GE(t.values.size(), 2u);
    }
}

TEST(Binning, MatchesAHandCount) {
  const std::vector<double> v{0.0, 0.5, 1.0, 1.99, 2.0, 179.9, 180.0, -1.0, 181.0, std::nan("")};
  const auto c = binCounts(v, 0.0, 180.0, 1.0);
  ASSERT_EQ(c.size(), 180u);
  EXPECT_EQ(c[0], 2u);   // 0, 0.5
  EXPECT_EQ(c[1], 2u);   // 1, 1.99
  EXPECT_EQ(c[2], 1u);   // 2
  EXPECT_EQ(c[179], 2u); // 179.9 and 180 itself
  std::size_t total = 0;
  for (auto k : c)
    total += k;
  EXPECT_EQ(total, 7u) << "-1, 181 and NaN are outside";

  const auto r = binCounts(std::vector<double>{0.89, 0.9, 0.95, 1.0, 1.1, 1.3}, 0.0, 2.0, 0.1);
  ASSERT_EQ(r.size(), 20u);
  EXPECT_EQ(r[8], 1u);  // 0.89
  EXPECT_EQ(r[9], 2u);  // 0.9, 0.95
  EXPECT_EQ(r[10], 1u); // 1.0
  EXPECT_EQ(r[11], 1u); // 1.1
  EXPECT_EQ(r[13], 1u); // 1.3

  EXPECT_EQ(binCount(0.0, 180.0, 0.1), 1800u) << "180/0.1 in doubles is 1800.0000000000002";
  EXPECT_EQ(binCount(0.0, 180.0, 7.0), 26u) << "a partial last bin";
  EXPECT_EQ(binCounts(std::vector<double>{180.0}, 0.0, 180.0, 7.0).back(), 1u);
}

TEST(Binning, AgreesWithCoreAngleHistogram) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> deg(0.0, 180.0);
  std::vector<double> v(5000);
  for (double& d : v)
    d = deg(rng);
  v.push_back(180.0);
  for (double w : {1.0, 2.5, 5.0})
    EXPECT_EQ(binCounts(v, 0.0, 180.0, w), histogramDegrees(v, w)) << "bin " << w;
}

TEST(CrossRatio, SpecTestVector) {
  const glm::dvec2 a{0.0, 0.0}, b{1.0, 0.0}, c{0.3, 0.8}, d{0.6, -0.7};
  EXPECT_NEAR(crossRatio(a, b, c, d), 0.702860963930553, 1e-14);
  // The same two triangles as a snapshot would hold them: counter-clockwise,
  // in any order and rotation, give the same single interior edge.
  const std::vector<glm::dvec2> pos{a, b, c, d};
  using Tri = std::array<std::uint32_t, 3>;
  for (const std::vector<Tri>& tris :
       {std::vector<Tri>{{0, 1, 2}, {1, 0, 3}}, std::vector<Tri>{{3, 1, 0}, {2, 0, 1}},
        std::vector<Tri>{{0, 3, 1}, {1, 2, 0}}}) {
    const auto rho = snapshotCrossRatios(pos, tris);
    ASSERT_EQ(rho.size(), 1u);
    EXPECT_NEAR(rho[0], 0.702860963930553, 1e-14);
  }
}

TEST(CrossRatio, SnapshotAgreesWithTheMesh) {
  const Mesh2 mesh = diskMesh(300, 5);
  const Snapshot2 s = Snapshot2::of(mesh, 0, 0.0);
  auto fromSnapshot = snapshotCrossRatios(s.positions, s.triangles);
  auto fromMesh = interiorCrossRatios(mesh);
  ASSERT_EQ(fromSnapshot.size(), fromMesh.size());
  std::sort(fromSnapshot.begin(), fromSnapshot.end());
  std::sort(fromMesh.begin(), fromMesh.end());
  for (std::size_t i = 0; i < fromMesh.size(); ++i)
    EXPECT_NEAR(fromSnapshot[i], fromMesh[i], 1e-12 * fromMesh[i]);
}

TEST(SnapshotMetrics2, AgreeWithTheQualityReport) {
  const Mesh2 mesh = diskMesh(500, 2);
  const Quality2 q = evaluate2(mesh);
  const Snapshot2 s = Snapshot2::of(mesh, 0, q.energy);
  const SnapshotMetrics2 m = computeMetrics2(s);
  EXPECT_EQ(m.anglesDeg.size(), 3 * s.triangles.size());
  EXPECT_NEAR(m.angleMinDeg, q.angleMinDeg, 1e-9);
  EXPECT_NEAR(m.angleMaxDeg, q.angleMaxDeg, 1e-9);
  EXPECT_DOUBLE_EQ(m.fracAngles50to70, q.fracAngles50to70);
  EXPECT_DOUBLE_EQ(m.fracMinAngleLt30, q.fracMinAngleLt30);
  EXPECT_DOUBLE_EQ(m.fracCrossRatio09to11, q.crossRatioFrac09to11);
  EXPECT_NEAR(m.energyRatio, q.energyRatio, 1e-12);
  EXPECT_EQ(binCounts(m.anglesDeg, 0.0, 180.0, 1.0), q.angleHistogram);
}

TEST(Inspector2, TriangleNumbers) {
  const Mesh2 mesh = diskMesh(100, 4);
  const Snapshot2 s = Snapshot2::of(mesh, 0, 0.0);
  for (int t : {0, int(s.triangles.size()) / 2, int(s.triangles.size()) - 1}) {
    const TriangleInspection r = inspectTriangle(s, t);
    ASSERT_TRUE(r.valid);
    EXPECT_NEAR(r.anglesDeg[0] + r.anglesDeg[1] + r.anglesDeg[2], 180.0, 1e-9);
    EXPECT_NEAR(r.lambda[0] + r.lambda[1] + r.lambda[2], r.energy, 1e-13);
    EXPECT_NEAR(r.energy, triangleEnergy(r.positions[0], r.positions[1], r.positions[2]), 1e-14);
    EXPECT_NEAR(r.energyRatio, double(s.energyRatio[std::size_t(t)]), 1e-6);
    const glm::dvec2 sum = r.gradient[0] + r.gradient[1] + r.gradient[2];
    EXPECT_NEAR(sum.x, 0.0, 1e-9);
    EXPECT_NEAR(sum.y, 0.0, 1e-9);
    for (std::size_t i = 0; i < 3; ++i)
      EXPECT_EQ(r.fixed[i], s.fixed[r.vertices[i]] != 0);
  }
  EXPECT_FALSE(inspectTriangle(s, -1).valid);
  EXPECT_FALSE(inspectTriangle(s, int(s.triangles.size())).valid);
}

TEST(EnergySeries, DeficitToTheBestEnergy) {
  WorkerStatus st;
  st.hasScene = true;
  st.initial.energy = 10.0;
  const std::vector<HistoryRow> h{{1, 11.0, 0, 0, 0}, {2, 11.5, 0, 0, 0}, {3, 11.75, 0, 0, 0}};
  std::vector<double> x, y;
  energySeries(st, h, false, x, y);
  EXPECT_EQ(x, (std::vector<double>{0, 1, 2, 3}));
  EXPECT_EQ(y, (std::vector<double>{10.0, 11.0, 11.5, 11.75}));
  energySeries(st, h, true, x, y);
  EXPECT_EQ(y, (std::vector<double>{1.75, 0.75, 0.25, 0.0})) << "the 0 is left for the log plot to drop";
  st.hasScene = false;
  energySeries(st, h, false, x, y);
  EXPECT_TRUE(x.empty());
}

TEST(MergeBins, KeepTheCounts) {
  std::vector<std::size_t> bins(180);
  std::iota(bins.begin(), bins.end(), std::size_t(1));
  const std::size_t total = std::accumulate(bins.begin(), bins.end(), std::size_t(0));
  for (int f : {1, 2, 3, 5, 7, 10}) {
    const auto merged = mergeBins(bins, f);
    EXPECT_EQ(merged.size(), (180u + std::size_t(f) - 1) / std::size_t(f)) << f;
    EXPECT_EQ(std::accumulate(merged.begin(), merged.end(), std::size_t(0)), total) << f;
    EXPECT_EQ(merged[0], std::accumulate(bins.begin(), bins.begin() + f, std::size_t(0))) << f;
  }
}

TEST(IterationSeries, StartAtIterationZero) {
  WorkerStatus st;
  std::vector<double> x, y;
  energySeries(st, {}, false, x, y);
  EXPECT_TRUE(x.empty()) << "no scene, no curve";
  st.hasScene = true;
  st.initial.energy = 10.0;
  st.initial.minAngleDeg = 1.5;
  std::vector<HistoryRow> h(2);
  h[0].iteration = 1;
  h[0].energy = 12.0;
  h[0].minAngleDeg = 3.0;
  h[1].iteration = 2;
  h[1].energy = 13.0;
  h[1].minAngleDeg = 4.0;
  energySeries(st, h, false, x, y);
  EXPECT_EQ(x, (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(y, (std::vector<double>{10, 12, 13}));
  energySeries(st, h, true, x, y);
  EXPECT_EQ(y, (std::vector<double>{3, 1, 0}));
  minAngleSeries(st, h, false, x, y);
  EXPECT_EQ(x, (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(y, (std::vector<double>{1.5, 3, 4}));
  st.initial.fracMinAngleLt10 = 0.25;
  h[0].fracMinAngleLt10 = 0.125;
  h[1].fracMinAngleLt10 = 0.0;
  minAngleSeries(st, h, true, x, y);
  EXPECT_EQ(y, (std::vector<double>{25, 12.5, 0})) << "in percent";
}

TEST(HistoryRowLookup, TheRowOfAnIterationOrNone) {
  std::vector<HistoryRow> h(3);
  for (int i = 0; i < 3; ++i)
    h[std::size_t(i)].iteration = i + 1;
  EXPECT_EQ(historyRow(h, 2), &h[1]);
  EXPECT_EQ(historyRow(h, 0), nullptr) << "iteration 0 has no row";
  EXPECT_EQ(historyRow(h, 4), nullptr) << "past the history";
  h[1].iteration = 7; // a history that does not number from 1
  EXPECT_EQ(historyRow(h, 2), nullptr);
}

} // namespace
} // namespace vdt::ui
