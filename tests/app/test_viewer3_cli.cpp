// The 3D window under a virtual X server, driven as a script would: `vdt gui
// --random N --dim 3 --frames K --screenshot F`. The screenshot must show the
// tets (colour-map faces in the mesh area), the colour bar and the panels.
#include "cli_test_util.h"

#include <gtest/gtest.h>

#include "png_reader.h"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

using ViewerRun = vdt_test::RunResult;

ViewerRun runUnderXvfb(const std::string& args) {
  return vdt_test::runVdt(args, "xvfb-run -a -s '-screen 0 1280x800x24' ");
}

// Faces coloured by viridis and lit: blue-purple to green-yellow, never grey,
// white or ImGui's near-black. Green over red marks the map's middle.
bool viridisLike(const std::array<int, 3>& c) {
  const int hi = std::max({c[0], c[1], c[2]}), lo = std::min({c[0], c[1], c[2]});
  return hi - lo > 40 && c[1] > c[0] + 20;
}

class Viewer3Cli : public vdt_test::ScratchDirTest {
protected:
  Viewer3Cli() : ScratchDirTest("vdt_viewer3d_") {}
  void SetUp() override {
    if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
      GTEST_SKIP() << "xvfb-run not installed";
    ScratchDirTest::SetUp();
  }
};

TEST_F(Viewer3Cli, WindowShowsTetsColourBarAndPanels) {
  const ViewerRun r =
      runUnderXvfb("gui --random 300 --dim 3 --play --frames 30 --screenshot " + path("w3.png"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("cube, 300 points"), std::string::npos) << r.out;
  const Png png(path("w3.png"));
  ASSERT_NE(png.px, nullptr);
  ASSERT_EQ(png.w, 1280);
  ASSERT_EQ(png.h, 800);

  // Panels: ImGui's dark theme at the bottom of the left column.
  const auto panel = png.at(150, 760);
  EXPECT_LT(panel[0] + panel[1] + panel[2], 3 * 80);

  // The mesh area (between the side panels, above the plots at 1280x800):
  // many distinct colours, a good share of them from the colour map.
  std::set<std::array<int, 3>> colours;
  int mapped = 0, samples = 0;
  for (int y = 40; y < 500; y += 2)
    for (int x = 330; x < 800; x += 2) {
      const auto c = png.at(x, y);
      colours.insert(c);
      mapped += viridisLike(c) ? 1 : 0;
      ++samples;
    }
  EXPECT_GT(colours.size(), 200u) << "a lit, coloured mesh, not a flat picture";
  EXPECT_GT(mapped, samples / 50) << "faces in colour-map colours";
  EXPECT_LT(mapped, samples) << "and background around them";

  // The colour bar: a column of colour-map pixels in the legend's column at
  // the right of the mesh area (the fitted view keeps the mesh left of it).
  int barColumnBest = 0;
  for (int x = 800; x < 972; ++x) {
    int run = 0;
    for (int y = 40; y < 520; ++y)
      run += viridisLike(png.at(x, y)) ? 1 : 0;
    barColumnBest = std::max(barColumnBest, run);
  }
  EXPECT_GT(barColumnBest, 100) << "a colour bar beside the mesh";
}

// The flip colour (overlay_marks.h's kFlipColour, orange-red: absent from
// viridis, the selection's amber and the moves' crimson), blended or not.
bool flipLike(const std::array<int, 3>& c) {
  return c[0] > 180 && c[1] > 35 && c[1] < 120 && c[2] < 60 && c[0] > c[1] + 100;
}

int flipPixels(const Png& png) {
  int n = 0;
  for (int y = 40; y < 520; ++y)
    for (int x = 310; x < 980; ++x)
      n += flipLike(png.at(x, y)) ? 1 : 0;
  return n;
}

// Every step shows its effect: after an iteration whose repair flipped, its
// flipped edges are marked in the flip colour over the mesh; iteration 0
// made no flips and shows none.
TEST_F(Viewer3Cli, FlippedEdgesAreMarkedAfterAnIterationWithFlips) {
  int marked[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const std::string shot = path("flips" + std::to_string(k) + ".png");
    const ViewerRun r = runUnderXvfb("gui --random 1000 --dim 3 --until-iteration " + std::to_string(k) +
                                     " --screenshot " + shot);
    ASSERT_EQ(r.code, 0) << r.out;
    const Png png(shot);
    ASSERT_NE(png.px, nullptr);
    marked[k] = flipPixels(png);
  }
  EXPECT_EQ(marked[0], 0) << "iteration 0 flipped nothing";
  EXPECT_GT(marked[1], 200) << "iteration 1's flips marked";
}

TEST_F(Viewer3Cli, MeshViewAloneAtTwiceTheSize) {
  const ViewerRun r =
      runUnderXvfb("gui --random 200 --domain cube-shell --frames 3 --no-panels --screenshot-scale 2 "
                   "--screenshot " +
                   path("m3.png"));
  ASSERT_EQ(r.code, 0) << r.out;
  const Png png(path("m3.png"));
  ASSERT_NE(png.px, nullptr);
  // The mesh area of the 1280x800 layout is about 666x528; twice that here.
  EXPECT_GT(png.w, 1200);
  EXPECT_LT(png.w, 1400);
  EXPECT_GT(png.h, 1000);
  EXPECT_LT(png.h, 1100);
  int mapped = 0;
  for (int y = 0; y < png.h; y += 4)
    for (int x = 0; x < png.w; x += 4)
      mapped += viridisLike(png.at(x, y)) ? 1 : 0;
  EXPECT_GT(mapped, 500);
  // No panels: the corners are the picture's white background.
  const auto corner = png.at(2, png.h - 3);
  EXPECT_GT(corner[0] + corner[1] + corner[2], 3 * 230);
}

} // namespace

namespace {

int iterationAtExit(const std::string& out) {
  const std::string key = "frames at iteration ";
  const auto at = out.find(key);
  return at == std::string::npos ? -1 : std::atoi(out.c_str() + at + key.size());
}

} // namespace

// The pace control: at most K iterations between two displayed frames, so a
// run can be watched step by step. Free running, a small mesh does many
// iterations per frame (until it converges); paced at K, no more than K.
TEST_F(Viewer3Cli, PacedPlayShowsAtMostOneIterationPerFrame) {
  const ViewerRun paced = runUnderXvfb("gui --random 300 --dim 3 --play --per-frame 1 --frames 25");
  ASSERT_EQ(paced.code, 0) << paced.out;
  const int k = iterationAtExit(paced.out);
  EXPECT_GE(k, 1) << paced.out;
  EXPECT_LE(k, 25) << paced.out;
  const ViewerRun twoD = runUnderXvfb("gui --random 300 --domain disk-ring --play --per-frame 2 --frames 25");
  ASSERT_EQ(twoD.code, 0) << twoD.out;
  const int k2 = iterationAtExit(twoD.out);
  EXPECT_GE(k2, 1) << twoD.out;
  EXPECT_LE(k2, 50) << "2D too: two per frame at most; " << twoD.out;
}

// --until-iteration K shows exactly iteration K, every time: two runs stop
// at the same iteration and save the same picture of the mesh, byte for
// byte (the panels show wall times, so the mesh view alone is compared);
// where --play --frames N stopped at 19 one run and 18 the next.
TEST_F(Viewer3Cli, UntilIterationCapturesExactlyThatIterationEveryTime) {
  for (const char* scene : {"--random 2000", "--random 3000 --dim 3"}) {
    std::string pictures[2];
    for (int run = 0; run < 2; ++run) {
      const std::string shot = path(run == 0 ? "k0.png" : "k1.png");
      const ViewerRun r =
          runUnderXvfb(std::string("gui ") + scene + " --until-iteration 5 --no-panels --screenshot " + shot);
      ASSERT_EQ(r.code, 0) << r.out;
      EXPECT_NE(r.out.find("stopped at iteration 5,"), std::string::npos) << r.out;
      pictures[run] = read(shot);
    }
    ASSERT_FALSE(pictures[0].empty()) << scene;
    EXPECT_EQ(pictures[0], pictures[1]) << scene;
  }
  // A run that converges first stops there and says so.
  const ViewerRun c = runUnderXvfb("gui --random 50 --until-iteration 100000");
  ASSERT_EQ(c.code, 0) << c.out;
  EXPECT_NE(c.out.find("stopped at iteration "), std::string::npos) << c.out;
  EXPECT_EQ(c.out.find("stopped at iteration 100000"), std::string::npos) << c.out;
}
