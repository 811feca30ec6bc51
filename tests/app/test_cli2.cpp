// The command-line contract of SPEC §3, exercised through the real `vdt`
// executable: outputs, JSON keys, exit codes and messages, atomic writes.
#include "cli_test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

using vdt_test::RunResult;
using vdt_test::runVdt;

using vdt_test::pngSize;

class Cli2 : public vdt_test::ScratchDirTest {
protected:
  Cli2() : ScratchDirTest("vdt_cli_") {}
};

// `vdt [gui] [SCENE]`: scene options without a subcommand are the
// visualiser's (here it stops at the missing display, not at parsing).
TEST_F(Cli2, SceneOptionsWithoutASubcommandOpenTheViewer) {
  const RunResult r = runVdt("--random 100 --dim 3 --frames 1", "env -u DISPLAY -u WAYLAND_DISPLAY ");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("no display"), std::string::npos) << r.out;
  EXPECT_EQ(runVdt("--help").code, 0);
}

TEST_F(Cli2, WithoutADisplayTheViewerSaysSoAndNamesTheHeadlessCommands) {
  const RunResult r = runVdt("", "env -u DISPLAY -u WAYLAND_DISPLAY ");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("no display"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("vdt render"), std::string::npos);
  EXPECT_NE(r.out.find("vdt optimize"), std::string::npos);
}

// The real window under a virtual X server: the README's run command, as a
// script would drive it. The screenshot must show the mesh (viridis colours
// in the middle) and the panels (ImGui's dark window background at the left).
TEST_F(Cli2, ViewerWindowUnderXvfbShowsMeshAndPanels) {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "xvfb-run not installed";
  const RunResult r = runVdt("gui --play --frames 60 --screenshot " + path("w.png"),
                             "xvfb-run -a -s '-screen 0 1280x800x24' ");
  ASSERT_EQ(r.code, 0) << r.out;
  int w = 0, h = 0, n = 0;
  unsigned char* px = stbi_load(path("w.png").c_str(), &w, &h, &n, 3);
  ASSERT_NE(px, nullptr);
  ASSERT_EQ(w, 1280);
  ASSERT_EQ(h, 800);
  auto at = [&](int x, int y) {
    const unsigned char* p = px + 3 * (y * w + x);
    return std::array<int, 3>{p[0], p[1], p[2]};
  };
  // Panels: ImGui's dark theme at the bottom of the left column.
  const auto panel = at(150, 760);
  EXPECT_LT(panel[0] + panel[1] + panel[2], 3 * 80)
      << "panel pixel " << panel[0] << "," << panel[1] << "," << panel[2];
  // Mesh: the middle of the view holds many distinct colours (viridis fill
  // and dark edges), not a flat background.
  std::set<std::array<int, 3>> colours;
  for (int y = 200; y < 320; y += 3)
    for (int x = 560; x < 720; x += 3)
      colours.insert(at(x, y));
  EXPECT_GT(colours.size(), 30u);
  stbi_image_free(px);
}

TEST_F(Cli2, ViewerScreenshotAtTwiceTheWindowSize) {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "xvfb-run not installed";
  const RunResult r =
      runVdt("gui --random 200 --frames 3 --screenshot-scale 2 --screenshot " + path("w2.png"),
             "xvfb-run -a -s '-screen 0 1280x800x24' ");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(pngSize(read(path("w2.png"))), std::make_pair(2560u, 1600u));
}

TEST_F(Cli2, TriangulateWritesAMesh) {
  const RunResult r = runVdt("triangulate --random 500 --domain disk-ring --seed 3 --out " + path("m.off"));
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string off = read(path("m.off"));
  EXPECT_EQ(off.rfind("OFF", 0), 0u);
}

TEST_F(Cli2, OptimizeWritesTheContractFiles) {
  const RunResult r =
      runVdt("optimize --random 300 --domain disk-ring --iters 50 --quiet --out " + path("res"));
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"before.off", "after.off", "stats.json", "history.csv", "before.png", "after.png"})
    EXPECT_TRUE(fs::exists(dir / "res" / f)) << f;
  const auto stats = nlohmann::json::parse(read(path("res/stats.json")));
  for (const char* k :
       {"dim", "vertices", "boundary_vertices", "iterations", "seconds", "converged", "before", "after"})
    EXPECT_TRUE(stats.contains(k)) << k;
  EXPECT_EQ(stats["dim"], 2);
  EXPECT_EQ(stats["vertices"], 300);
  EXPECT_EQ(stats["boundary_vertices"], 61); // round(2π·√(300/π))
  for (const char* q : {"before", "after"})
    for (const char* k :
         {"simplices", "energy", "energy_ratio", "delaunay", "inverted", "angle_min_deg", "angle_max_deg",
          "frac_min_angle_lt_30", "frac_angles_50_70", "cross_ratio_frac_0_9_1_1", "angle_histogram"})
      EXPECT_TRUE(stats[q].contains(k)) << q << "." << k;
  EXPECT_EQ(stats["after"]["delaunay"], true);
  EXPECT_EQ(stats["after"]["inverted"], 0);
  EXPECT_EQ(stats["after"]["angle_histogram"].size(), 180u);
  EXPECT_GT(stats["after"]["energy"].get<double>(), stats["before"]["energy"].get<double>());

  // history.csv: a header, iteration 0, then one row per iteration.
  std::istringstream csv(read(path("res/history.csv")));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "iteration,energy,max_displacement,flips,seconds");
  int rows = 0;
  while (std::getline(csv, line))
    ++rows;
  EXPECT_EQ(rows, stats["iterations"].get<int>() + 1);
}

TEST_F(Cli2, EvalPrintsTheQualityOfAMeshAsItIs) {
  ASSERT_EQ(runVdt("triangulate --random 200 --out " + path("m.ply")).code, 0);
  const RunResult r = runVdt("eval " + path("m.ply"));
  ASSERT_EQ(r.code, 0) << r.out;
  const auto q = nlohmann::json::parse(r.out);
  EXPECT_EQ(q["delaunay"], true);
  EXPECT_EQ(q["inverted"], 0);
  EXPECT_GT(q["simplices"].get<int>(), 300);
  EXPECT_LE(q["energy_ratio"].get<double>(), 1.0);
}

TEST_F(Cli2, UsersPointFileWithCommentsAndDuplicates) {
  write("p.xyz", "# my points\n0 0\n1, 0\n0\t1\n1 1 # corner\n0.4 0.6\n0.4 0.6\n");
  const RunResult r = runVdt("optimize --in " + path("p.xyz") + " --quiet --out " + path("res"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("merged 1 duplicate point"), std::string::npos) << r.out;
}

TEST_F(Cli2, BadLineNamesFileAndLineWithExit2) {
  write("bad.xyz", "0 0\n1 0\n0 one\n");
  const RunResult r = runVdt("triangulate --in " + path("bad.xyz") + " --out " + path("m.off"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("bad.xyz:3"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "m.off"));
}

TEST_F(Cli2, CollinearPointsAreAnErrorAndKeepAnExistingOutput) {
  write("line.txt", "0 0\n1 1\n2 2\n");
  write("m.off", "precious");
  const RunResult r = runVdt("triangulate --in " + path("line.txt") + " --out " + path("m.off"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("collinear"), std::string::npos) << r.out;
  EXPECT_EQ(read(path("m.off")), "precious");
}

TEST_F(Cli2, MissingFileAndBadUsageExit2) {
  EXPECT_EQ(runVdt("eval " + path("nope.off")).code, 2);
  EXPECT_EQ(runVdt("triangulate --random 10").code, 2); // --out missing
  EXPECT_EQ(runVdt("optimize --random 10 --scheme newton --out x").code, 2);
  EXPECT_EQ(runVdt("frobnicate").code, 2);
  EXPECT_EQ(runVdt("triangulate --random 100 --dim 3 --out " + path("m.off")).code, 2);
}

TEST_F(Cli2, ThesisSchemeRunsFromTheCommandLine) {
  const RunResult r = runVdt(
      "optimize --random 100 --scheme thesis --step 0.001 --iters 5 --check --quiet --out " + path("res"));
  ASSERT_EQ(r.code, 0) << r.out;
  const auto stats = nlohmann::json::parse(read(path("res/stats.json")));
  EXPECT_EQ(stats["iterations"], 5);
  EXPECT_GT(stats["after"]["energy"].get<double>(), stats["before"]["energy"].get<double>());
}

TEST_F(Cli2, RenderDrawsASceneOffscreenAtTheRequestedSize) {
  const RunResult r = runVdt("render --random 300 --domain square --size 640x400 --out " + path("s.png"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(pngSize(read(path("s.png"))), std::make_pair(640u, 400u));
}

TEST_F(Cli2, RenderDrawsAMeshFileAsItIs) {
  ASSERT_EQ(runVdt("triangulate --random 200 --out " + path("m.obj")).code, 0);
  const RunResult r = runVdt("render " + path("m.obj") + " --color-by min-angle --out " + path("m.png"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(pngSize(read(path("m.png"))), std::make_pair(1280u, 800u));
}

TEST_F(Cli2, RenderRejectsBadSizesAndNonPngOutputs) {
  EXPECT_EQ(runVdt("render --random 100 --size 12x34x --out " + path("x.png")).code, 2);
  EXPECT_EQ(runVdt("render --random 100 --size 0x10 --out " + path("x.png")).code, 2);
  EXPECT_EQ(runVdt("render --random 100 --out " + path("x.jpg")).code, 2);
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

} // namespace
