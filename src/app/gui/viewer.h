#pragma once
// The interactive visualiser: a GLFW window over the optimisation thread,
// the mesh drawn by the render layer and the ImGui panels of the ui layer.
// One Viewer2 owns the window, the worker, the renderer and the panels; all GL
// work happens on the thread that runs it.
#include "app/cli/scene_input.h"

#include <optional>

struct GLFWwindow;

#include <string>

namespace vdt {

struct ViewerOptions {
  SceneOptions scene; // empty: disk-ring, 1000 points, seed 1
  int frames = 0;     // > 0: run this many frames, then exit (scripts, tests)
  // >= 0: run exactly this many iterations, show iteration K (or the one the
  // run converged at before it), save the screenshot, exit: the same picture
  // every time, where --play --frames N depends on the machine's speed.
  int untilIteration = -1;
  // Lecture mode: the panels' font, sizes and widths and the picture's
  // title, colour bar and lines this many times larger (0.5 to 4).
  double uiScale = 1.0;
  std::string screenshot;  // with frames: save the window here first
  int screenshotScale = 1; // 1, 2 or 4 times the window
  bool screenshotPanels = true;
  bool play = false;                 // start the optimiser at once
  int perFrame = 0;                  // with play: at most this many iterations per frame (0: no limit)
  std::string energy = "hyperbolic"; // the optimiser's energy at start: hyperbolic | odt | cvt
  // The split view: this energy's run beside the first (empty: none).
  std::string split;
  std::string scheme = "fast"; // the optimiser's scheme at start: fast | thesis
  double step = 0.0;           // its step (0: the scheme's default)
  bool stepSchedule = false;   // thesis: halve ε when the energy stalls (scheme.h)
  int width = 1280;
  int height = 800;
};

// Returns the exit code. Without a display it says so and returns 2. The
// window opens on the 2D or the 3D view, as the scene's dimension says; a
// scene of the other dimension (the panel's 2D / 3D choice, a file loaded or
// dropped) replaces the view in the same window.
int runViewer(const ViewerOptions& options);

// How one view's session in the window ended: its exit code, the frames it
// drew, and the scene the other dimension's view is to open, if any.
struct ViewEnd {
  int code = 0;
  int frames = 0;
  std::optional<SceneOptions> next;
  // The energy and the split view's (empty: none) at the end, which the
  // other dimension's view takes on.
  std::string energy, split;
};
ViewEnd runView2(GLFWwindow* window, const ViewerOptions& options);
ViewEnd runView3(GLFWwindow* window, const ViewerOptions& options); // viewer3.cpp

} // namespace vdt
