// The real windows under a virtual X server, with a real pointer: xdotool
// moves it, presses and releases the buttons, as a hand would. A click on
// the mesh inspects the element under it; a drag moves the view (3D: orbits
// by 0.4 degrees a pixel; 2D: pans) and leaves the inspected element alone.
// What the window ends with comes from the last line of a scripted run.
#include "cli_test_util.h"

#include <gtest/gtest.h>
#include <stb/stb_image.h> // the implementation is test_cli2.cpp's

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>

namespace {

class ViewerMouse : public vdt_test::ScratchDirTest {
protected:
  ViewerMouse() : ScratchDirTest("vdt_mouse_") {}
  void SetUp() override {
    ASSERT_EQ(std::system("command -v xvfb-run > /dev/null 2>&1 && command -v xdotool > /dev/null 2>&1"), 0)
        << "xvfb-run and xdotool are needed (scripts/setup.sh installs them)";
    ScratchDirTest::SetUp();
  }

  // Runs `vdt ARGS` in a 1280x800 virtual screen and, once its scene is
  // loaded and its window is up, the xdotool commands `actions`, then
  // Ctrl+Q; returns vdt's exit code and output, which ends with what the
  // window showed. The window sits at the screen's origin (no window
  // manager), so pointer positions are window positions.
  vdt_test::RunResult runWithPointer(const std::string& args, const std::string& actions) {
    write("drive.sh",
          "cd \"$(dirname \"$0\")\"\n" // screenshots go to the scratch directory
          "log=\"$1\"; shift\n"
          "timeout 120 \"$@\" > \"$log\" 2>&1 &\n"
          "pid=$!\n"
          "i=0\n"
          "until grep -q '^vdt: loaded' \"$log\" || [ $i -ge 300 ]; do sleep 0.1; i=$((i+1)); done\n"
          "timeout 30 xdotool search --sync --name 'vdt' > /dev/null\n"
          "sleep 0.5\n"
          "timeout 30 xdotool " +
              actions +
              "\n"
              // Ctrl+Q, held for a few frames as a hand would.
              "timeout 30 xdotool keydown ctrl keydown q sleep 0.3 keyup q keyup ctrl\n"
              "wait $pid\n"
              "code=$?\n"
              "cat \"$log\"\n"
              "exit $code\n");
    return vdt_test::runCommand("xvfb-run -a -s '-screen 0 1280x800x24' sh " + path("drive.sh") + " " +
                                path("vdt.log") + " " + VDT_EXECUTABLE + " " + args);
  }
};

// Steps of a drag half a second apart, so that each lands in a frame of its own.
// The drag ends left of the mesh, over the background: a release that picked
// would clear the inspector.
constexpr const char* kClickThenDrag = "mousemove 640 260 sleep 0.5 click 1 sleep 0.5 "
                                       "mousedown 1 sleep 0.5 mousemove 500 280 sleep 0.5 "
                                       "mousemove 330 300 sleep 0.5 mouseup 1 sleep 0.5";

TEST_F(ViewerMouse, In3DAClickInspectsATetAndADragOrbits) {
  const auto r = runWithPointer(std::string("gui --random 300 --dim 3"), kClickThenDrag);
  ASSERT_EQ(r.code, 0) << r.out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      r.out, m, std::regex("camera yaw (-?[0-9.]+) pitch (-?[0-9.]+), tet ([0-9]+) inspected")))
      << r.out;
  // From yaw 30, pitch 20: (-310, 40) pixels at 0.4 degrees each.
  EXPECT_DOUBLE_EQ(std::stod(m[1]), 30.0 + 0.4 * 310);
  EXPECT_DOUBLE_EQ(std::stod(m[2]), 20.0 + 0.4 * 40);
}

TEST_F(ViewerMouse, In3DAClickOnTheBackgroundClearsTheInspector) {
  const auto r =
      runWithPointer(std::string("gui --random 300 --dim 3"),
                     "mousemove 640 260 sleep 0.5 click 1 sleep 0.5 mousemove 330 20 sleep 0.5 click 1 "
                     "sleep 0.5");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("window closed after"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("camera yaw 30.0 pitch 20.0\n"), std::string::npos) << r.out; // no tet, no orbit
}

TEST_F(ViewerMouse, In2DAClickInspectsATriangleAndADragPans) {
  const std::string scene = "gui --random 300 --domain disk-ring";
  const auto still = vdt_test::runVdt(scene + " --frames 2", "xvfb-run -a -s '-screen 0 1280x800x24' ");
  ASSERT_EQ(still.code, 0) << still.out;
  const std::regex centre("view centre \\((-?[0-9.e+-]+), (-?[0-9.e+-]+)\\)(, triangle ([0-9]+) inspected)?");
  std::smatch before;
  ASSERT_TRUE(std::regex_search(still.out, before, centre)) << still.out;
  EXPECT_FALSE(before[3].matched);

  const auto r = runWithPointer(scene, kClickThenDrag);
  ASSERT_EQ(r.code, 0) << r.out;
  std::smatch after;
  ASSERT_TRUE(std::regex_search(r.out, after, centre)) << r.out;
  EXPECT_TRUE(after[3].matched) << r.out; // the click picked; the drag did not pick again
  // Dragged left and down: the mesh follows the pointer, so the view's
  // centre moves right and up in mesh coordinates (y up).
  EXPECT_GT(std::stod(after[1]), std::stod(before[1])) << r.out;
  EXPECT_GT(std::stod(after[2]), std::stod(before[2])) << r.out;
}

// Where the panels put the dimension's radio buttons in a 1280x800 window
// (the ui tests check that they send the command): "3D" in the 2D window,
// "2D" in the 3D window (one row higher: the 2D panel says whether the run
// converged), both below the run buttons' two rows (Reset has its own).
constexpr const char* kClick3DRadio = "mousemove 63 386 sleep 0.5 click 1 sleep 2";
constexpr const char* kClick2DRadio = "mousemove 18 369 sleep 0.5 click 1 sleep 2";

TEST_F(ViewerMouse, TheDimensionChoiceSwitchesTheViewInTheSameWindow) {
  const auto r = runWithPointer("gui --random 300 --domain disk-ring",
                                std::string(kClick3DRadio) + " " + kClick2DRadio + " " + kClick3DRadio);
  ASSERT_EQ(r.code, 0) << r.out;
  const std::size_t a = r.out.find("loaded disk-ring, 300 points"),
                    b = r.out.find("loaded cube, 300 points", a),
                    c = r.out.find("loaded disk-ring, 300 points", b), d = r.out.find("loaded cube", c);
  EXPECT_NE(d, std::string::npos) << "2D, then 3D, 2D and 3D again:\n" << r.out;
  EXPECT_NE(r.out.find("window closed after"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("camera yaw 30.0 pitch 20.0"), std::string::npos) << "the 3D view closed last:\n"
                                                                         << r.out;
}

// In the split view a click inspects the run of the half it falls in: the
// right half's mesh is the second run's (its triangle, its circumcircle);
// a click in the left half goes back to the first run.
TEST_F(ViewerMouse, InTheSplitViewAClickInspectsTheRunOfItsHalf) {
  const std::string scene = "gui --random 300 --domain disk-ring --split odt";
  // The mesh view's halves in a 1280x800 window: x 307-640 and 640-973, the
  // disk near the middle of each.
  const auto right = runWithPointer(scene, "mousemove 720 277 sleep 0.5 click 1 sleep 0.5");
  ASSERT_EQ(right.code, 0) << right.out;
  EXPECT_TRUE(std::regex_search(right.out, std::regex("triangle [0-9]+ inspected in the right half\n")))
      << right.out;
  const auto back =
      runWithPointer(scene, "mousemove 720 277 sleep 0.5 click 1 sleep 0.5 mousemove 388 277 sleep 0.5 "
                            "click 1 sleep 0.5");
  ASSERT_EQ(back.code, 0) << back.out;
  EXPECT_TRUE(std::regex_search(back.out, std::regex("triangle [0-9]+ inspected\n"))) << back.out;
}

// The split view goes with the scene into the other dimension's view: the
// 3D view opens with the same two energies side by side.
TEST_F(ViewerMouse, TheSplitViewGoesIntoTheOtherDimension) {
  const auto r = runWithPointer("gui --random 300 --domain disk-ring --split cvt", kClick3DRadio);
  ASSERT_EQ(r.code, 0) << r.out;
  const std::size_t cube = r.out.find("loaded cube, 300 points");
  ASSERT_NE(cube, std::string::npos) << r.out;
  EXPECT_NE(r.out.find("beside it cvt at iteration 0", cube), std::string::npos) << r.out;
}

// D turns the split view on in the middle of a run: the second run (ODT,
// the panel's default) catches up with the first's iteration, and N then
// steps both; D again turns it off.
TEST_F(ViewerMouse, DSplitsTheViewMidRunAndBothRunsStepTogether) {
  const std::string steps = "key --delay 40 n sleep 0.3 key --delay 40 n sleep 0.3 ";
  const auto on = runWithPointer("gui --random 300", "mousemove 640 260 sleep 0.3 " + steps +
                                                         "key --delay 40 d sleep 1 key --delay 40 n sleep 1");
  ASSERT_EQ(on.code, 0) << on.out;
  EXPECT_NE(on.out.find("frames at iteration 3, energy "), std::string::npos) << on.out;
  EXPECT_NE(on.out.find("beside it odt at iteration 3, energy "), std::string::npos) << on.out;

  const auto off = runWithPointer("gui --random 300 --split cvt",
                                  "mousemove 640 260 sleep 0.3 " + steps + "key --delay 40 d sleep 1");
  ASSERT_EQ(off.code, 0) << off.out;
  EXPECT_NE(off.out.find("frames at iteration 2, energy "), std::string::npos) << off.out;
  EXPECT_EQ(off.out.find("beside it"), std::string::npos) << off.out;
}

// The timeline moves both halves of the split view: Left shows the first
// run's iteration before, and the second run its state of that iteration.
TEST_F(ViewerMouse, TheTimelineKeysMoveBothRunsOfTheSplitView) {
  const auto r = runWithPointer("gui --random 300 --split cvt",
                                "mousemove 640 260 sleep 0.3 key --delay 40 n sleep 0.3 key --delay 40 n "
                                "sleep 0.3 key --delay 40 n sleep 0.5 key --delay 40 Left sleep 1");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("frames at iteration 2, energy "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("a past state: the run is at iteration 3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("beside it cvt at iteration 2, energy "), std::string::npos) << r.out;
}

// Idle, the window waits for input instead of redrawing ten times a second
// (a frame of 10^5 tets costs llvmpipe 0.1 s): three seconds with nothing
// to do draw only the first frames and those of the closing key.
TEST_F(ViewerMouse, AnIdleWindowDrawsOnlyForInput) {
  for (const char* scene : {"gui --random 300 --dim 3", "gui --random 300 --domain disk-ring"}) {
    const auto r = runWithPointer(scene, "sleep 3");
    ASSERT_EQ(r.code, 0) << r.out;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m, std::regex("window closed after ([0-9]+) frames"))) << r.out;
    EXPECT_LT(std::stoi(m[1]), 20) << scene << ": an idle window kept drawing\n" << r.out;
  }
}

TEST_F(ViewerMouse, TwoScreenshotsInOneSecondKeepBoth) {
  const auto r =
      runWithPointer("gui --random 200 --domain disk-ring",
                     "mousemove 640 300 keydown s sleep 0.2 keyup s sleep 0.2 keydown s sleep 0.2 keyup s "
                     "sleep 0.5");
  ASSERT_EQ(r.code, 0) << r.out;
  int pngs = 0;
  for (const auto& f : std::filesystem::directory_iterator(dir))
    pngs += f.path().extension() == ".png" ? 1 : 0;
  EXPECT_EQ(pngs, 2) << r.out;
}

// A presenter's clicker sends taps of a few milliseconds, shorter than a
// frame of a large mesh: each one is a step all the same. The taps come
// while the window is busy drawing the steps before them (10^5 tets under
// software rendering: a tenth of a second a frame), when both halves of a
// tap arrive between two frames.
TEST_F(ViewerMouse, ShortKeyTapsAreNotLost) {
  // 20 taps of 20 ms, as a presenter's clicker sends them, at 10^4
  // elements and more in both dimensions: 20 iterations, none lost.
  std::string taps;
  for (int k = 0; k < 20; ++k)
    taps += "key --delay 20 n sleep 0.12 ";
  for (const char* scene : {"gui --random 15000 --dim 3", "gui --random 10000"}) {
    const auto r = runWithPointer(scene, taps + "sleep 4");
    ASSERT_EQ(r.code, 0) << r.out;
    // A loaded machine may still be running the last steps when the window
    // closes: shown and still to run add up to the 20 taps.
    const std::regex state("closed after [0-9]+ frames at iteration ([0-9]+),([^\n]*)");
    const std::regex owedSteps(", ([0-9]+) steps? still to run");
    std::smatch m, o;
    ASSERT_TRUE(std::regex_search(r.out, m, state)) << r.out;
    const std::string rest = m[2];
    const bool behind = std::regex_search(rest, o, owedSteps);
    const int shown = std::stoi(m[1]), owed = behind ? std::stoi(o[1]) : 0;
    EXPECT_EQ(shown + owed, 20) << scene << ":\n" << r.out;
  }
}

} // namespace

namespace {

// The energy the close message states ("..., energy E, ...").
double energyAtExit(const std::string& out) {
  const std::regex energy("closed after [0-9]+ frames at [^\\n]*energy ([-0-9.e+]+)");
  std::smatch m;
  return std::regex_search(out, m, energy) ? std::stod(m[1]) : -1.0;
}

} // namespace

// Each vertex step (V, thesis scheme) shows its effect: the energy the window
// shows changes at once, and the close message says how far it got.
TEST_F(ViewerMouse, VertexStepsUpdateTheEnergyShown) {
  const std::string scene = "gui --random 200 --scheme thesis --step 0.01";
  const auto still = runWithPointer(scene, "sleep 0.5");
  ASSERT_EQ(still.code, 0) << still.out;
  std::string taps;
  for (int k = 0; k < 5; ++k)
    taps += "key --delay 40 v sleep 0.3 ";
  const auto r = runWithPointer(scene, taps + "sleep 1");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("at iteration 0, 5 vertex steps into iteration 1, energy "), std::string::npos)
      << r.out;
  const double e0 = energyAtExit(still.out), e5 = energyAtExit(r.out);
  ASSERT_GT(e0, 0.0) << still.out;
  EXPECT_NE(e5, e0) << r.out;
}

// Shift + drag takes the vertex under the pointer (2D): the energy shown
// changes while the view stays where it was; a plain drag would have panned.
TEST_F(ViewerMouse, AShiftDragMovesAVertexNotTheView) {
  const std::string scene = "gui --random 5000";
  const auto still = runWithPointer(scene, "sleep 0.5");
  ASSERT_EQ(still.code, 0) << still.out;
  const auto r =
      runWithPointer(scene, "mousemove 640 260 sleep 0.3 keydown shift sleep 0.2 mousedown 1 sleep 0.3 "
                            "mousemove 660 270 sleep 0.3 mousemove 690 280 sleep 0.3 mouseup 1 "
                            "sleep 0.2 keyup shift sleep 0.5");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::regex centre("view centre \\(([-0-9.e+]+), ([-0-9.e+]+)\\)");
  std::smatch a, b;
  ASSERT_TRUE(std::regex_search(still.out, a, centre)) << still.out;
  ASSERT_TRUE(std::regex_search(r.out, b, centre)) << r.out;
  EXPECT_EQ(a[1], b[1]) << "the view did not pan";
  EXPECT_EQ(a[2], b[2]);
  EXPECT_NE(energyAtExit(r.out), energyAtExit(still.out)) << r.out;
  EXPECT_NE(r.out.find("at iteration 0,"), std::string::npos) << "a drag is no iteration: " << r.out;
}

// The same in 3D: the vertex follows the pointer in the plane facing the
// screen, the energy changes, the camera does not orbit.
TEST_F(ViewerMouse, In3DAShiftDragMovesAVertexNotTheCamera) {
  const std::string scene = "gui --random 20000 --dim 3";
  const auto still = runWithPointer(scene, "sleep 0.5");
  ASSERT_EQ(still.code, 0) << still.out;
  const auto r =
      runWithPointer(scene, "mousemove 640 260 sleep 0.3 keydown shift sleep 0.2 mousedown 1 sleep 0.4 "
                            "mousemove 650 265 sleep 0.4 mousemove 660 270 sleep 0.4 mouseup 1 "
                            "sleep 0.2 keyup shift sleep 1");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("camera yaw 30.0 pitch 20.0"), std::string::npos)
      << "the camera did not orbit: " << r.out;
  EXPECT_NE(energyAtExit(r.out), energyAtExit(still.out)) << r.out;
}

namespace {

// Pixels of the overlays' crimson (overlay_marks.h) in a PNG; the renderer
// never draws it.
int crimsonPixels(const std::string& path) {
  int w = 0, h = 0, n = 0;
  unsigned char* px = stbi_load(path.c_str(), &w, &h, &n, 3);
  if (!px)
    return -1;
  int count = 0;
  for (int i = 0; i < w * h; ++i) {
    const unsigned char* p = px + 3 * i;
    count += std::abs(p[0] - 220) < 25 && p[1] < 60 && std::abs(p[2] - 60) < 30 ? 1 : 0;
  }
  stbi_image_free(px);
  return count;
}

} // namespace

// A screenshot of the mesh alone keeps the overlays: the inspected
// triangle's gradient arrows are in it.
TEST_F(ViewerMouse, AScreenshotWithoutPanelsKeepsTheOverlays) {
  // The window saves at frame 40 and ends by itself, before the Ctrl+Q that
  // follows the actions (idle, it draws a frame every 0.1 s at least).
  const std::string args = "gui --random 300 --frames 40 --no-panels --screenshot ";
  const auto plain = runWithPointer(args + path("plain.png"), "sleep 8");
  ASSERT_EQ(plain.code, 0) << plain.out;
  const auto inspected =
      runWithPointer(args + path("inspected.png"), "mousemove 640 260 sleep 0.3 click 1 sleep 8");
  ASSERT_EQ(inspected.code, 0) << inspected.out;
  ASSERT_NE(inspected.out.find("inspected"), std::string::npos) << inspected.out;
  EXPECT_EQ(crimsonPixels(path("plain.png")), 0);
  EXPECT_GT(crimsonPixels(path("inspected.png")), 20);
}

// The timeline from the keyboard: Left goes back a state, Right forward,
// Home to iteration 0, End to the newest; N from a past state branches the
// run from it.
TEST_F(ViewerMouse, TheTimelineKeysShowPastStatesAndStepBranches) {
  const std::string scene = "gui --random 300";
  std::string steps;
  for (int k = 0; k < 5; ++k)
    steps += "key --delay 40 n sleep 0.3 ";
  const auto back =
      runWithPointer(scene, steps + "key --delay 40 Left sleep 0.3 key --delay 40 Left sleep 0.5");
  ASSERT_EQ(back.code, 0) << back.out;
  EXPECT_NE(back.out.find("frames at iteration 3, energy "), std::string::npos) << back.out;
  EXPECT_NE(back.out.find("(a past state: the run is at iteration 5)"), std::string::npos) << back.out;

  const auto around =
      runWithPointer(scene, steps + "key --delay 40 Home sleep 0.3 key --delay 40 Right sleep 0.3 "
                                    "key --delay 40 End sleep 0.3 key --delay 40 Left sleep 0.5");
  ASSERT_EQ(around.code, 0) << around.out;
  EXPECT_NE(around.out.find("frames at iteration 4, energy "), std::string::npos) << around.out;

  const auto branch = runWithPointer(
      scene,
      steps + "key --delay 40 Left sleep 0.3 key --delay 40 Left sleep 0.3 key --delay 40 n sleep 0.5");
  ASSERT_EQ(branch.code, 0) << branch.out;
  EXPECT_NE(branch.out.find("frames at iteration 4, energy "), std::string::npos) << branch.out;
  EXPECT_EQ(branch.out.find("a past state"), std::string::npos) << branch.out;
}
