#include "app/gui/window_session.h"

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "core/base/errors.h"
#include "render/gl/gl_loader.h"
#include "render/gl/image.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <new>

namespace vdt {
namespace {

// vdt_YYYYMMDD_HHMMSS.png in the working directory; a second screenshot in
// the same second gets _2, _3, ... rather than replacing the first.
std::string timestampedName() {
  const std::time_t t = std::time(nullptr);
  char stem[64];
  std::strftime(stem, sizeof stem, "vdt_%Y%m%d_%H%M%S", std::localtime(&t));
  std::string name = std::string(stem) + ".png";
  std::error_code ec;
  for (int k = 2; std::filesystem::exists(name, ec) && k < 10000; ++k)
    name = std::string(stem) + "_" + std::to_string(k) + ".png";
  return name;
}

} // namespace

int runInWindow(const ViewerOptions& options, const char* noDisplay,
                const std::function<int(GLFWwindow*)>& session) {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) {
    std::cerr << noDisplay;
    return 2;
  }
  glfwSetErrorCallback([](int, const char* text) { std::cerr << "vdt: GLFW: " << text << "\n"; });
  if (!glfwInit()) {
    std::cerr << noDisplay;
    return 2;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(options.width, options.height, "vdt", nullptr, nullptr);
  if (!window) {
    std::cerr << "vdt: could not open an OpenGL 3.3 core window on this display\n";
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  int code = 0;
  try {
    render::loadGl(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress));
    if (!options.screenshot.empty()) {
      // This GL's limit, before any frame runs (the CLI checks 16384).
      GLint maxRenderbuffer = 0, maxViewport[2] = {0, 0};
      glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxRenderbuffer);
      glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxViewport);
      const int limit = std::min({maxRenderbuffer, maxViewport[0], maxViewport[1]});
      const int side = std::max(options.width, options.height) * options.screenshotScale;
      if (limit > 0 && side > limit)
        throw InputError("--screenshot-scale " + std::to_string(options.screenshotScale) + " at --size " +
                         std::to_string(options.width) + "x" + std::to_string(options.height) + " needs " +
                         std::to_string(side) + " pixels a side; this OpenGL draws at most " +
                         std::to_string(limit));
    }
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr; // the default layout every time, no file left behind
    ImGui::StyleColorsDark();
    if (options.uiScale != 1.0) {
      // Lecture mode: ImGui's font rasterised at the larger size (sharp, not
      // a scaled bitmap) and every padding and spacing scaled with it.
      ImFontConfig font;
      font.SizePixels = static_cast<float>(13.0 * options.uiScale);
      ImGui::GetIO().Fonts->AddFontDefault(&font);
      ImGui::GetStyle().ScaleAllSizes(static_cast<float>(options.uiScale));
    }
    // The scroll and key callbacks are installed by the WindowSession and
    // chain to the backend's; the others are the backend's own.
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    code = session(window); // GL objects and the worker go before the context
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  } catch (const InputError& e) {
    std::cerr << "vdt: error: " << e.what() << "\n";
    code = 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "vdt: error: out of memory\n";
    code = 1;
  } catch (const std::exception& e) {
    std::cerr << "vdt: internal error: " << e.what() << "\n";
    code = 1;
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  return code;
}

WindowSession::WindowSession(GLFWwindow* window, const ViewerOptions& options)
    : window_(window), options_(options) {
  glfwSetWindowUserPointer(window_, this);
  glfwSetDropCallback(window_, [](GLFWwindow* w, int count, const char** paths) {
    if (count > 0)
      static_cast<WindowSession*>(glfwGetWindowUserPointer(w))->dropped_ = paths[0];
  });
  glfwSetScrollCallback(window_, [](GLFWwindow* w, double dx, double dy) {
    ImGui_ImplGlfw_ScrollCallback(w, dx, dy); // the backend's own, chained
    static_cast<WindowSession*>(glfwGetWindowUserPointer(w))->scroll_ += dy;
  });
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int scancode, int action, int mods) {
    ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods); // the backend's own, chained
    // Ctrl+Q closes the window, as in most desktop programs; read here, with
    // the modifiers of the press itself: on a slow frame the whole chord can
    // come and go between two frames, and a tap replayed later would find
    // Ctrl up (a window test under load hung at 120 s that way).
    if (key == GLFW_KEY_Q && action == GLFW_PRESS && (mods & GLFW_MOD_CONTROL) != 0)
      glfwSetWindowShouldClose(w, GLFW_TRUE);
    if (action != GLFW_REPEAT)
      static_cast<WindowSession*>(glfwGetWindowUserPointer(w))->keyTaps_.keyEvent(key, action == GLFW_PRESS);
  });
}

int WindowSession::run() {
  int& frame = frames_;
  for (; !glfwWindowShouldClose(window_) && !nextScene_; ++frame) {
    drawFrame();
    if (options_.untilIteration >= 0 && showsFinishedIteration(options_.untilIteration)) {
      beforeScreenshot();
      drawFrame(); // with the state the panels show, geometry included
      if (!options_.screenshot.empty())
        saveScreenshot(options_.screenshotScale, options_.screenshotPanels, options_.screenshot);
      say("stopped at " + shownState(), false);
      return 0;
    }
    if (options_.frames > 0 && frame + 1 >= options_.frames) {
      if (!options_.screenshot.empty())
        saveScreenshot(options_.screenshotScale, options_.screenshotPanels, options_.screenshot);
      say("stopped after " + std::to_string(options_.frames) + " frames at " + shownState(), false);
      sayFrameStats();
      return 0;
    }
    applyCommands();
    glfwSwapBuffers(window_);
    frameStats_.frameShown(shownPublished());
    // An idle window draws nothing until input comes (a frame of 10^5 tets
    // costs llvmpipe 0.1 s), but a few frames after each event, which ImGui
    // needs to settle (popups open, hover states follow). A scripted run
    // (--frames) still draws one at least every 0.1 s, so that it ends.
    if (!idle()) {
      quietFrames_ = 0;
      glfwPollEvents();
    } else if (quietFrames_ < kSettleFrames) {
      ++quietFrames_;
      glfwPollEvents();
    } else if (options_.frames > 0 || options_.untilIteration >= 0) {
      glfwWaitEventsTimeout(0.1);
    } else {
      glfwWaitEvents();
      quietFrames_ = 0;
    }
  }
  if (nextScene_)
    return 0; // the other view takes the window over
  // What was shown last, for whoever ran it from a script or a terminal.
  say("window closed after " + std::to_string(frame) + " frames at " + shownState(), false);
  sayFrameStats();
  return 0;
}

void WindowSession::sayFrameStats() {
  if (const std::string s = frameStats_.summary(); !s.empty())
    say("frame rate: " + s, false);
}

// Everything of one frame up to (not including) the swap.
void WindowSession::drawFrame() {
  update();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  keyTaps_.beginFrame(ImGui::GetIO());
  ImGui::NewFrame();
  buildUi();
  ImGui::Render();

  int fbw = 0, fbh = 0;
  glfwGetFramebufferSize(window_, &fbw, &fbh);
  render::Framebuffer::bindDefault();
  glViewport(0, 0, fbw, fbh);
  const glm::vec4 bg = background();
  glClearColor(bg.r, bg.g, bg.b, bg.a);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  drawMeshInto(0, 1.0, fbh);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

double WindowSession::contentScale() const {
  int w = 0, h = 0, fbw = 0, fbh = 0;
  glfwGetWindowSize(window_, &w, &h);
  glfwGetFramebufferSize(window_, &fbw, &fbh);
  return w > 0 ? double(fbw) / double(w) : 1.0;
}

render::PixelRect WindowSession::meshRect(double scale) const {
  const ui::PanelRect& r = meshArea();
  const double s = contentScale() * scale;
  const ImVec2 origin = meshAlone_ ? ImVec2(0, 0) : r.min;
  const double width = std::floor((r.max.x - r.min.x) * s);
  return {std::floor(origin.x * s), std::floor(origin.y * s), std::floor(width / double(meshPanes())),
          std::floor((r.max.y - r.min.y) * s)};
}

glm::dvec2 WindowSession::foldIntoFirstPane(glm::dvec2 pixel) const {
  const double w = meshRect(1.0).width;
  if (meshPanes() > 1 && w > 0.0 && pixel.x >= w)
    pixel.x -= w * std::min(std::floor(pixel.x / w), double(meshPanes() - 1));
  return pixel;
}

int WindowSession::paneAt(const glm::dvec2& at) const {
  const double w = meshRect(1.0).width;
  if (meshPanes() < 2 || w <= 0.0)
    return 0;
  const double x = (at.x - double(meshArea().min.x)) * contentScale();
  return std::clamp(int(std::floor(x / w)), 0, meshPanes() - 1);
}

float WindowSession::paneOffset(int pane) const {
  return float(double(pane) * meshRect(1.0).width / contentScale());
}

ui::PanelRect WindowSession::paneArea(int pane) const {
  ui::PanelRect r = meshArea();
  if (meshPanes() > 1) {
    r.min.x += paneOffset(pane);
    r.max.x = r.min.x + paneOffset(1);
  }
  return r;
}

ImDrawList* WindowSession::paneDrawList(int pane) const {
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const ui::PanelRect clip = paneArea(pane);
  dl->PushClipRect(clip.min, clip.max, true);
  return dl;
}

bool WindowSession::cursorInMeshArea() const {
  const ImVec2 p = ImGui::GetIO().MousePos;
  const ui::PanelRect& area = meshArea();
  return p.x >= area.min.x && p.x < area.max.x && p.y >= area.min.y && p.y < area.max.y;
}

void WindowSession::drawMeshInto(GLuint target, double scale, int targetH) {
  if (!hasMesh())
    return;
  const render::PixelRect r = meshRect(scale);
  const int w = int(r.width), h = int(r.height);
  if (w < 16 || h < 16)
    return;
  if (!meshFbo_ || meshFbo_->width() != w || meshFbo_->height() != h)
    meshFbo_.emplace(w, h);
  const int panes = meshPanes();
  const int x0 = int(r.x), y0 = targetH - int(r.y) - h; // GL rows start at the bottom
  const glm::vec4 bg = background();
  for (int pane = 0; pane < panes; ++pane) {
    meshFbo_->bind();
    glClearColor(bg.r, bg.g, bg.b, bg.a); // a pane whose run has no state yet stays empty
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    drawMesh(pane, scale, w, h);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, meshFbo_->id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
    const int x = x0 + pane * w;
    glBlitFramebuffer(0, 0, w, h, x, y0, x + w, y0 + h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, target);
  if (panes > 1) {
    // A grey rule between the halves, as wide as a line at this scale.
    const int rule = std::max(2, int(std::lround(2.0 * contentScale() * scale)));
    glEnable(GL_SCISSOR_TEST);
    for (int pane = 1; pane < panes; ++pane) {
      glScissor(x0 + pane * w - rule / 2, y0, rule, h);
      glClearColor(0.55f, 0.55f, 0.55f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
    }
    glDisable(GL_SCISSOR_TEST);
  }
}

void WindowSession::saveScreenshot(int scale, bool withPanels, const std::string& path) {
  int fbw = 0, fbh = 0;
  glfwGetFramebufferSize(window_, &fbw, &fbh);
  beforeScreenshot();
  render::Image image;
  if (!withPanels) {
    const render::PixelRect r = meshRect(scale);
    render::Framebuffer target(int(r.width) * meshPanes(), int(r.height));
    target.bind();
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    meshAlone_ = true; // draw into a target whose origin is the mesh area's
    drawMeshInto(target.id(), scale, target.height());
    meshAlone_ = false;
    target.bind();
    drawOverlaysInto(scale);
    image = render::readPixels(target.width(), target.height());
  } else {
    const int w = fbw * scale, h = fbh * scale;
    render::Framebuffer target(w, h);
    target.bind();
    const glm::vec4 bg = background();
    glClearColor(bg.r, bg.g, bg.b, bg.a);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    drawMeshInto(target.id(), scale, h);
    ImDrawData* dd = ImGui::GetDrawData();
    const ImVec2 oldScale = dd->FramebufferScale;
    dd->FramebufferScale = ImVec2(oldScale.x * float(scale), oldScale.y * float(scale));
    target.bind();
    ImGui_ImplOpenGL3_RenderDrawData(dd);
    dd->FramebufferScale = oldScale;
    image = render::readPixels(w, h);
  }
  render::Framebuffer::bindDefault();
  render::writePng(image, path);
  say("screenshot saved to " + absolute(path) + " (" + std::to_string(image.width) + "x" +
          std::to_string(image.height) + ")",
      false);
}

// The overlays (vertex moves, gradient arrows, the circumcircle) are on
// ImGui's background draw list of the frame just drawn: drawn alone over the
// mesh area, they go into a picture of the mesh without its panels too.
void WindowSession::drawOverlaysInto(int scale) {
  ImDrawList* overlay = ImGui::GetBackgroundDrawList();
  const ImDrawData* frame = ImGui::GetDrawData();
  if (!frame || overlay->VtxBuffer.Size == 0)
    return;
  const ui::PanelRect& area = meshArea();
  ImDrawData d;
  d.Valid = true;
  d.CmdLists = &overlay;
  d.CmdListsCount = 1;
  d.TotalVtxCount = overlay->VtxBuffer.Size;
  d.TotalIdxCount = overlay->IdxBuffer.Size;
  d.DisplayPos = area.min;
  d.DisplaySize = ImVec2(area.max.x - area.min.x, area.max.y - area.min.y);
  d.FramebufferScale =
      ImVec2(frame->FramebufferScale.x * float(scale), frame->FramebufferScale.y * float(scale));
  ImGui_ImplOpenGL3_RenderDrawData(&d);
}

void WindowSession::saveScreenshot(const ui::Screenshot& s) {
  saveScreenshot(s.scale, s.withPanels, timestampedName());
}

void WindowSession::announceLoaded(const std::string& description, std::size_t duplicates) {
  const std::string title = "vdt - " + description;
  glfwSetWindowTitle(window_, title.c_str());
  say("loaded " + description +
          (duplicates ? " (" + std::to_string(duplicates) + (duplicates == 1 ? " duplicate" : " duplicates") +
                            " merged)"
                      : ""),
      false);
}

void WindowSession::say(const std::string& text, bool error) {
  message_ = text;
  messageIsError_ = error;
  // Flushed: a script reading the output through a pipe or a file sees each
  // line when it happens (a scene loaded, a screenshot saved), not at exit.
  (error ? std::cerr : std::cout) << (error ? "vdt: error: " : "vdt: ") << text << std::endl;
}

std::string WindowSession::absolute(const std::string& path) {
  std::error_code ec;
  const auto p = std::filesystem::absolute(path, ec);
  return ec ? path : p.string();
}

void WindowSession::reporting(const std::function<void()>& action) {
  try {
    action();
  } catch (const std::exception& e) {
    say(e.what(), true);
  }
}

} // namespace vdt
