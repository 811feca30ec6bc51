// `vdt optimize --restarts K` (2D and 3D) and `--escape` (3D) through the
// real executable: stats.json carries what they did, with real values, the
// line on stderr says so, and the result is the best run, valid and Delaunay.
#include "cli_test_util.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using vdt_test::RunResult;
using vdt_test::runVdt;

namespace {

class CliRestartsEscape : public vdt_test::ScratchDirTest {
protected:
  CliRestartsEscape() : ScratchDirTest("vdt_cli_restarts_") {}
  nlohmann::json stats(const std::string& out) const {
    return nlohmann::json::parse(read(path(out + "/stats.json")));
  }
};

TEST_F(CliRestartsEscape, RestartsAreReportedAndKeepTheBestIn2D) {
  const RunResult plain = runVdt("optimize --random 1000 --seed 1 --no-pictures --quiet --out " + path("a"));
  ASSERT_EQ(plain.code, 0) << plain.out;
  const RunResult r = runVdt("optimize --random 1000 --seed 1 --restarts 3 --no-pictures --out " + path("b"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("restarts: 3 tried"), std::string::npos) << r.out;
  const nlohmann::json a = stats("a"), b = stats("b");
  EXPECT_EQ(a["restarts"]["tried"], 0);
  const auto& rs = b["restarts"];
  EXPECT_EQ(rs["tried"], 3);
  ASSERT_EQ(rs["energies"].size(), 4u);
  // The optimiser's sum and eval's compensated one agree to rounding.
  EXPECT_NEAR(rs["energies"][0].get<double>(), a["after"]["energy"].get<double>(),
              1e-9 * a["after"]["energy"].get<double>());
  EXPECT_GE(rs["improved"].get<int>(), 1);
  EXPECT_GE(b["after"]["energy"].get<double>(), a["after"]["energy"].get<double>());
  EXPECT_NEAR(b["after"]["energy"].get<double>(),
              rs["energies"][rs["best_run"].get<std::size_t>()].get<double>(),
              1e-9 * b["after"]["energy"].get<double>());
  EXPECT_TRUE(b["after"]["delaunay"].get<bool>());
  EXPECT_EQ(b["after"]["inverted"], 0);
  EXPECT_GE(b["after"]["angle_min_deg"].get<double>(), b["before"]["angle_min_deg"].get<double>());
  // Deterministic for a seed.
  ASSERT_EQ(
      runVdt("optimize --random 1000 --seed 1 --restarts 3 --no-pictures --quiet --out " + path("c")).code,
      0);
  EXPECT_EQ(stats("c")["restarts"]["energies"], rs["energies"]);
}

TEST_F(CliRestartsEscape, EscapeAndRestartsIn3D) {
  const RunResult r =
      runVdt("optimize --random 1000 --dim 3 --seed 1 --restarts 1 --escape --no-pictures --check "
             "--out " +
             path("e"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("sliver escape: interior slivers"), std::string::npos) << r.out;
  const nlohmann::json s = stats("e");
  EXPECT_EQ(s["restarts"]["tried"], 1);
  const auto& e = s["escape"];
  for (const char* key : {"slivers_before", "slivers_after", "moves_tried", "moves_accepted"})
    ASSERT_TRUE(e.contains(key)) << key;
  EXPECT_GT(e["moves_tried"].get<int>(), 0);
  EXPECT_LT(e["slivers_after"].get<int>(), e["slivers_before"].get<int>());
  EXPECT_GE(e["energy_after"].get<double>(), e["energy_before"].get<double>());
  EXPECT_EQ(e["slivers_after"], s["after"]["interior_slivers"]);
  EXPECT_TRUE(s["after"]["delaunay"].get<bool>());
  EXPECT_EQ(s["after"]["inverted"], 0);
}

TEST_F(CliRestartsEscape, EscapeIsA3DOptionAndRestartsAreBounded) {
  const RunResult r = runVdt("optimize --random 200 --escape --no-pictures --quiet --out " + path("f"));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("applies to 3D"), std::string::npos) << r.out;
  EXPECT_EQ(runVdt("optimize --random 200 --restarts -1 --out " + path("g")).code, 2);
}

// --best turns on what measured best for the worst element: restarts in
// 2D, the sliver escape in 3D; either way the worst element is no worse.
TEST_F(CliRestartsEscape, BestIsRestartsIn2DAndTheEscapeIn3D) {
  const RunResult two = runVdt("optimize --random 500 --seed 2 --best --no-pictures --out " + path("d"));
  ASSERT_EQ(two.code, 0) << two.out;
  EXPECT_NE(two.out.find("--best: --restarts 3"), std::string::npos) << two.out;
  const nlohmann::json d = stats("d");
  EXPECT_EQ(d["restarts"]["tried"], 3);
  ASSERT_TRUE(d.contains("polish")) << d.dump();
  EXPECT_TRUE(d["polish"]["delaunay_kept"].get<bool>()); // 2D: the polish keeps Delaunay
  EXPECT_GE(d["after"]["angle_min_deg"].get<double>(), d["before"]["angle_min_deg"].get<double>());

  const RunResult three =
      runVdt("optimize --random 600 --dim 3 --seed 2 --best --no-pictures --out " + path("e"));
  ASSERT_EQ(three.code, 0) << three.out;
  EXPECT_NE(three.out.find("--best: --escape"), std::string::npos) << three.out;
  const nlohmann::json e = stats("e");
  ASSERT_TRUE(e.contains("escape")) << e.dump();
  EXPECT_EQ(e["restarts"]["tried"], 0);
  ASSERT_TRUE(e.contains("polish")) << e.dump();
  EXPECT_NE(three.out.find("no longer Delaunay"), std::string::npos) << three.out;
}

// The 2D --best on random points (issue 12's disk target, at 2000 points):
// the hull refined, the restarts compared by their polished smallest angle
// and the one kept that scored highest, past 30°, valid and Delaunay.
TEST_F(CliRestartsEscape, BestRefinesTheHullAndKeepsTheRunThePolishTakesFurthest) {
  const RunResult r = runVdt("optimize --random 2000 --best --no-pictures --out " + path("h"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("--refine-hull"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("found a higher polished min angle"), std::string::npos) << r.out;
  const nlohmann::json s = stats("h");
  ASSERT_TRUE(s.contains("refine_hull")) << s.dump();
  EXPECT_GT(s["refine_hull"]["vertices_moved"].get<int>(), 20);
  // The hull's edges are split, its area kept to 1e-9.
  EXPECT_EQ(s["boundary"]["kept"], false);
  EXPECT_LT(s["boundary"]["area_relative_change"].get<double>(), 1e-9);
  const auto& rs = s["restarts"];
  ASSERT_EQ(rs["scores"].size(), 4u) << rs.dump();
  double best = 0.0;
  for (const auto& x : rs["scores"])
    best = std::max(best, x.get<double>());
  EXPECT_EQ(rs["scores"][rs["best_run"].get<std::size_t>()].get<double>(), best);
  EXPECT_NEAR(s["after"]["angle_min_deg"].get<double>(), best, 1e-9);
  EXPECT_GT(s["after"]["angle_min_deg"].get<double>(), 30.0);
  EXPECT_TRUE(s["after"]["delaunay"].get<bool>());
}

// --refine-hull is for point clouds: a mesh's boundary is its domain's own.
TEST_F(CliRestartsEscape, RefineHullLeavesAMeshsBoundaryAsItIs) {
  const RunResult r =
      runVdt("optimize --in " + std::string(VDT_TEST_DATA) +
             "/square_with_hole.poly --refine-hull --no-pictures --iters 5 --out " + path("i"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("--refine-hull applies to point clouds"), std::string::npos) << r.out;
}

} // namespace
