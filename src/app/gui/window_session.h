#pragma once
// What the 2D and 3D visualisers share around their own worker, renderer
// and panels: the GLFW window with its OpenGL 3.3 core context and Dear
// ImGui (runInWindow), and WindowSession, the base of both viewers, with
// the frame loop, the dropped file and the wheel, the mesh view's offscreen
// target and its blit into the window, screenshots and the message line.
// All GL work happens on the thread that runs the window.
#include "app/gui/frame_stats.h"
#include "app/gui/viewer.h"
#include "ui/panels/panels2.h"

#include "render/gl/framebuffer.h"
#include "render/view/view2.h"
#include "ui/widgets/key_taps.h"

#include <chrono>
#include <functional>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>
#include <optional>
#include <string>
#include <utility>
#include <variant>

struct GLFWwindow;

namespace vdt {

// Opens the window, runs `session` in it (the viewer is made, run and gone
// inside, before the context) and closes everything again. Returns the
// session's exit code; 2 without a display (after printing noDisplay) or
// for bad input, 1 when no window opens or on an internal error.
int runInWindow(const ViewerOptions& options, const char* noDisplay,
                const std::function<int(GLFWwindow*)>& session);

class WindowSession {
public:
  WindowSession(GLFWwindow* window, const ViewerOptions& options);
  virtual ~WindowSession() = default;
  WindowSession(const WindowSession&) = delete;
  WindowSession& operator=(const WindowSession&) = delete;

  // Frames until the window closes, until options.frames are drawn (the
  // last one saved to options.screenshot), or until switchTo. Returns the
  // exit code.
  int run();
  int framesDrawn() const { return frames_; }
  // The scene of the other dimension's view that switchTo asked for.
  std::optional<SceneOptions> takeNextScene() { return std::exchange(nextScene_, std::nullopt); }

protected:
  // Key presses shorter than a frame; the panels take the queued presses
  // of the shortcuts that add up (PanelInputs::taps).
  ui::KeyTaps keyTaps_;
  // Takes the worker's newest state for this frame (before the UI frame).
  virtual void update() = 0;
  // The panels and overlays, between ImGui's NewFrame and Render; keeps
  // what the user asked for for applyCommands.
  virtual void buildUi() = 0;
  // Applies what buildUi kept (see applyEach); runs after a screenshot
  // could read the frame.
  virtual void applyCommands() = 0;
  // True when nothing moves without input: the loop then waits for events.
  virtual bool idle() const = 0;
  // The optimiser has done all it was asked to and the frame shows its
  // latest state: iteration `iteration`, or an earlier one it converged at
  // (the steps still owed are then dropped).
  virtual bool showsFinishedIteration(int iteration) = 0;
  virtual bool hasMesh() const = 0;
  // Where the panels left the mesh view, in window coordinates.
  virtual const ui::PanelRect& meshArea() const = 0;
  virtual glm::vec4 background() const = 0;
  // What the window shows, for the line a scripted run (--frames) ends with,
  // e.g. "iteration 12".
  virtual std::string shownState() const = 0;
  // When the snapshot shown was published (FrameStats); none: a default time.
  virtual std::chrono::steady_clock::time_point shownPublished() const { return {}; }
  // The mesh view's halves: 2 in the split view (two runs side by side,
  // one camera), else 1.
  virtual int meshPanes() const { return 1; }
  // Draws pane `pane` of the mesh view into the bound width x height target
  // at `scale` times the window, framing the mesh first when it needs it.
  virtual void drawMesh(int pane, double scale, int width, int height) = 0;
  // Before a screenshot is drawn: bring what lags behind (geometry built in
  // the background) up to the state the panels show.
  virtual void beforeScreenshot() {}

  // Runs applyOne on each command of `commands`, then on a LoadFile for a
  // file dropped on the window; one that throws is reported on the message
  // line and the others still run.
  template <class Commands, class ApplyOne> void applyEach(const Commands& commands, ApplyOne&& applyOne) {
    for (const auto& c : commands.list)
      reporting([&] { std::visit(applyOne, c); });
    if (!dropped_.empty()) {
      const std::string path = std::exchange(dropped_, {});
      reporting([&] { applyOne(ui::LoadFile{path}); });
    }
  }

  double contentScale() const;
  // The mesh area in framebuffer pixels at `scale` times the window; in
  // the split view its left half, the first pane (the second lies right
  // of it, as wide).
  render::PixelRect meshRect(double scale) const;
  // A pixel of the mesh view (meshRect(1) coordinates, framebuffer pixels)
  // moved from the pane it falls in to the same place in the first: the
  // camera is one for both panes.
  glm::dvec2 foldIntoFirstPane(glm::dvec2 pixel) const;
  // The pane under a window position (0 but in the split view's right half).
  int paneAt(const glm::dvec2& at) const;
  // How far right of the first pane `pane` lies, and its rectangle, in
  // window coordinates (where the overlays are drawn).
  float paneOffset(int pane) const;
  ui::PanelRect paneArea(int pane) const;
  // The background draw list (where the overlays go) clipped to a pane, so
  // that a mark never spills into the other half; the caller pops the clip.
  ImDrawList* paneDrawList(int pane) const;
  bool cursorInMeshArea() const;
  // The wheel's turn since the last call.
  double takeScroll() { return std::exchange(scroll_, 0.0); }

  // A PNG of this frame: the mesh view alone, or the whole window with its
  // panels, at `scale` times the window's size (rendered offscreen).
  void saveScreenshot(int scale, bool withPanels, const std::string& path);
  // The frame's overlays alone over the bound target of the mesh area, at
  // `scale` times the window (a screenshot without panels).
  void drawOverlaysInto(int scale);
  // The same under a timestamped name in the working directory.
  void saveScreenshot(const ui::Screenshot& s);

  // The window's title and the message after a scene was loaded.
  void announceLoaded(const std::string& description, std::size_t duplicates);
  // Ends this session after the frame: the other dimension's view opens
  // `scene` in the same window (viewer.h's runViewer).
  void switchTo(const SceneOptions& scene) { nextScene_ = scene; }
  void saySaved(const std::string& what, const std::string& path) {
    say(what + " saved to " + absolute(path), false);
  }
  // The message line of the panels, echoed on stdout (stderr for errors).
  void say(const std::string& text, bool error);
  void sayFrameStats(); // FrameStats' summary, once the window stops
  static std::string absolute(const std::string& path);

  GLFWwindow* window_;
  ViewerOptions options_;
  std::string message_;
  bool messageIsError_ = false;

private:
  void drawFrame();
  // Draws the mesh view into the framebuffer `target` (0: the window),
  // whose height is targetH, at `scale` times the window.
  void drawMeshInto(GLuint target, double scale, int targetH);
  void reporting(const std::function<void()>& action);

  std::optional<render::Framebuffer> meshFbo_;
  bool meshAlone_ = false; // a screenshot of the mesh view: its area starts at the target's origin
  std::string dropped_;
  double scroll_ = 0.0;
  std::optional<SceneOptions> nextScene_;
  int frames_ = 0;
  FrameStats frameStats_;
  // Frames drawn since the window last had something to do; it waits for
  // input once there were kSettleFrames of them.
  static constexpr int kSettleFrames = 3;
  int quietFrames_ = 0;
};

} // namespace vdt
