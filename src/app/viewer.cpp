#include "viewer.h"
#include "viewer3d.h"

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/mesh_io2d.h"
#include "core/predicates.h"
#include "core/scenes.h"
#include "optim/triangle_energy.h"
#include "optim/worker2d.h"
#include "render/framebuffer.h"
#include "render/gl_loader.h"
#include "render/image.h"
#include "render/layout2.h"
#include "render/mesh_renderer2.h"
#include "ui/panels.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <glm/geometric.hpp>
#include <iostream>
#include <optional>

namespace vdt {
namespace {

constexpr const char* kNoDisplay =
    "vdt: no display: the visualiser needs a window (DISPLAY is not set or cannot be opened).\n"
    "Headless, the same pictures and results come from:\n"
    "  vdt render --random 1000 --domain disk-ring --out mesh.png\n"
    "  vdt optimize --random 1000 --domain disk-ring --out result/   (before.png, after.png, stats.json)\n"
    "or run the window under a virtual display: xvfb-run -a vdt\n";

std::string timestampedName() {
  const std::time_t t = std::time(nullptr);
  char name[64];
  std::strftime(name, sizeof name, "vdt_%Y%m%d_%H%M%S.png", std::localtime(&t));
  return name;
}

Mesh2 meshOfSnapshot(const Snapshot2& s) {
  Mesh2 m;
  for (const auto& p : s.positions)
    m.add_vertex({p.x, p.y, 0.0});
  for (const auto& t : s.triangles)
    m.add_face(Mesh2::VertexHandle(int(t[0])), Mesh2::VertexHandle(int(t[1])),
               Mesh2::VertexHandle(int(t[2])));
  return m;
}

class Viewer {
public:
  Viewer(GLFWwindow* window, const ViewerOptions& options) : window_(window), options_(options) {
    glfwSetWindowUserPointer(window_, this);
    glfwSetDropCallback(window_, [](GLFWwindow* w, int count, const char** paths) {
      if (count > 0)
        static_cast<Viewer*>(glfwGetWindowUserPointer(w))->dropped_ = paths[0];
    });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double dx, double dy) {
      ImGui_ImplGlfw_ScrollCallback(w, dx, dy); // the backend's own, chained
      static_cast<Viewer*>(glfwGetWindowUserPointer(w))->scroll_ += dy;
    });
    panels_.optimiser.options = worker_.options();
  }

  void loadInitialScene() {
    SceneOptions scene = options_.scene;
    if (scene.in.empty() && scene.random == 0) {
      scene.random = 1000;
      scene.domain = "disk-ring";
      scene.seed = 1;
    }
    if (scene.in.empty())
      panels_.scene.spec = {scene.domain.empty() ? "disk" : scene.domain, scene.random, scene.seed};
    load(loadScene(scene));
    if (options_.play)
      worker_.play();
  }

  int run() {
    for (int frame = 0; !glfwWindowShouldClose(window_); ++frame) {
      const ui::UiCommands commands = drawFrame();
      if (options_.frames > 0 && frame + 1 >= options_.frames) {
        if (!options_.screenshot.empty())
          saveScreenshot(options_.screenshotScale, options_.screenshotPanels, options_.screenshot);
        break;
      }
      apply(commands);
      glfwSwapBuffers(window_);
      // An idle run needs no 100% CPU: wait for input, but wake for the
      // worker's next snapshot while it iterates.
      if (worker_.status().idle)
        glfwWaitEventsTimeout(0.1);
      else
        glfwPollEvents();
    }
    return 0;
  }

private:
  // Everything of one frame up to (not including) the swap; returns what
  // the user asked for, applied after a screenshot could read the frame.
  ui::UiCommands drawFrame() {
    snapshot_ = worker_.latest();
    status_ = worker_.status();
    history_ = worker_.history();
    if (snapshot_)
      renderer_.update(*snapshot_);

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    ui::PanelInputs in{snapshot_, status_, history_, message_, messageIsError_};
    ui::UiCommands commands;
    ui::drawPanels(in, panels_, commands);
    handleMouse();
    drawGradientArrows();
    drawVertexStep();
    ImGui::Render();

    int fbw = 0, fbh = 0;
    glfwGetFramebufferSize(window_, &fbw, &fbh);
    render::Framebuffer::bindDefault();
    glViewport(0, 0, fbw, fbh);
    const glm::vec4 bg = style().background;
    glClearColor(bg.r, bg.g, bg.b, bg.a);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    drawMeshInto(0, 1.0, fbw, fbh);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    return commands;
  }

  double contentScale() const {
    int w = 0, h = 0, fbw = 0, fbh = 0;
    glfwGetWindowSize(window_, &w, &h);
    glfwGetFramebufferSize(window_, &fbw, &fbh);
    return w > 0 ? double(fbw) / double(w) : 1.0;
  }

  // The mesh area in framebuffer pixels at `scale` times the window.
  render::PixelRect meshRect(double scale) const {
    const ui::PanelRect& r = panels_.layout.mesh;
    const double s = contentScale() * scale;
    return {std::floor(r.min.x * s), std::floor(r.min.y * s), std::floor((r.max.x - r.min.x) * s),
            std::floor((r.max.y - r.min.y) * s)};
  }

  render::Style2 style(double scale = 1.0) const {
    render::Style2 s;
    const ui::ViewSettings& v = panels_.view;
    s.quantity = static_cast<render::Quantity2>(v.colourBy);
    s.showEdges = v.showEdges;
    s.showFixed = v.showFixed;
    s.showFlipped = v.showFlipped;
    s.showLegend = v.showLegend;
    s.highlightTriangle = v.selectedTriangle;
    s.uiScale = static_cast<float>(contentScale() * scale);
    // The statistics panel lists the counts; the title keeps to what changes.
    if (snapshot_) {
      char title[96];
      std::snprintf(title, sizeof title, "iteration %d   E = %.6f", snapshot_->iteration, snapshot_->energy);
      s.title = title;
    }
    return s;
  }

  // Draws the mesh view into the bound framebuffer `target` (0: the
  // window), whose size is targetW x targetH, at `scale` times the window.
  void drawMeshInto(GLuint target, double scale, int /*targetW*/, int targetH) {
    if (!snapshot_)
      return;
    const render::PixelRect r = meshRect(scale);
    const int w = int(r.width), h = int(r.height);
    if (w < 16 || h < 16)
      return;
    if (!meshFbo_ || meshFbo_->width() != w || meshFbo_->height() != h)
      meshFbo_.emplace(w, h);
    if (needFit_ && scale == 1.0) {
      view_ = render::fitView(renderer_.bounds(), style(), w, h);
      needFit_ = false;
    }
    meshFbo_->bind();
    renderer_.draw(scale == 1.0 ? view_ : view_.scaled(scale), style(scale), w, h);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, meshFbo_->id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
    const int x0 = int(r.x), y0 = targetH - int(r.y) - h; // GL rows start at the bottom
    glBlitFramebuffer(0, 0, w, h, x0, y0, x0 + w, y0 + h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, target);
  }

  void handleMouse() {
    const ImGuiIO& io = ImGui::GetIO();
    const double wheel = scroll_;
    scroll_ = 0.0;
    if (io.WantCaptureMouse || !snapshot_) {
      dragging_ = false;
      return;
    }
    const ui::PanelRect& area = panels_.layout.mesh;
    const double s = contentScale();
    const glm::dvec2 cursor((io.MousePos.x - area.min.x) * s, (io.MousePos.y - area.min.y) * s);
    const render::PixelRect r = meshRect(1.0);
    const bool inside = io.MousePos.x >= area.min.x && io.MousePos.x < area.max.x &&
                        io.MousePos.y >= area.min.y && io.MousePos.y < area.max.y;
    if (inside && wheel != 0.0)
      view_.zoomAbout(cursor, std::pow(1.15, wheel), int(r.width), int(r.height));
    if (ImGui::IsMouseClicked(0) && inside) {
      dragging_ = true;
      pressAt_ = cursor;
    }
    if (dragging_ && ImGui::IsMouseDown(0)) {
      view_.panPixels(glm::dvec2(io.MouseDelta.x, io.MouseDelta.y) * s);
    }
    if (dragging_ && ImGui::IsMouseReleased(0)) {
      dragging_ = false;
      if (glm::length(cursor - pressAt_) < 3.0)
        pick(view_.pixelToMesh(cursor, int(r.width), int(r.height)));
    }
  }

  // The triangle under a mesh point, for the inspector.
  void pick(const glm::dvec2& p) {
    const Snapshot2& s = *snapshot_;
    for (std::size_t t = 0; t < s.triangles.size(); ++t) {
      const auto& tri = s.triangles[t];
      if (predicates::orient2d(s.positions[tri[0]], s.positions[tri[1]], p) >= 0 &&
          predicates::orient2d(s.positions[tri[1]], s.positions[tri[2]], p) >= 0 &&
          predicates::orient2d(s.positions[tri[2]], s.positions[tri[0]], p) >= 0) {
        panels_.view.selectedTriangle = int(t);
        return;
      }
    }
    panels_.view.selectedTriangle = -1;
  }

  // The energy gradient at the inspected triangle's vertices, as arrows
  // scaled so the longest is 40% of the triangle's longest edge.
  void drawGradientArrows() {
    const int t = panels_.view.selectedTriangle;
    if (!snapshot_ || !panels_.view.showGradients || t < 0 || std::size_t(t) >= snapshot_->triangles.size())
      return;
    const auto& tri = snapshot_->triangles[std::size_t(t)];
    glm::dvec2 p[3];
    for (int k = 0; k < 3; ++k)
      p[k] = snapshot_->positions[tri[std::size_t(k)]];
    const TriangleEnergyGradient g = triangleEnergyGradient(p[0], p[1], p[2]);
    double longestEdge = 0.0, longestGrad = 0.0;
    for (int k = 0; k < 3; ++k) {
      longestEdge = std::max(longestEdge, glm::length(p[(k + 1) % 3] - p[k]));
      longestGrad = std::max(longestGrad, glm::length(g.grad[std::size_t(k)]));
    }
    if (!(longestGrad > 0.0))
      return;
    const render::PixelRect r = meshRect(1.0);
    const ui::PanelRect& area = panels_.layout.mesh;
    const double s = contentScale();
    auto toScreen = [&](const glm::dvec2& q) {
      const glm::dvec2 px = view_.meshToPixel(q, int(r.width), int(r.height));
      return ImVec2(float(area.min.x + px.x / s), float(area.min.y + px.y / s));
    };
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    const ImU32 colour = IM_COL32(220, 20, 60, 255);
    for (int k = 0; k < 3; ++k) {
      const glm::dvec2 tip = p[k] + g.grad[std::size_t(k)] * (0.4 * longestEdge / longestGrad);
      const ImVec2 a = toScreen(p[k]), b = toScreen(tip);
      dl->AddLine(a, b, colour, 2.5f);
      const glm::dvec2 d = glm::dvec2(b.x - a.x, b.y - a.y);
      const double len = glm::length(d);
      if (len < 4.0)
        continue;
      const glm::dvec2 u = d / len, n(-u.y, u.x);
      auto at = [&](double back, double side) {
        return ImVec2(float(b.x - u.x * back + n.x * side), float(b.y - u.y * back + n.y * side));
      };
      dl->AddTriangleFilled(b, at(10, 5), at(10, -5), colour);
    }
  }

  // A thesis vertex step: where the vertex was, where it went.
  void drawVertexStep() {
    if (!snapshot_ || snapshot_->movedVertex < 0)
      return;
    const render::PixelRect r = meshRect(1.0);
    const ui::PanelRect& area = panels_.layout.mesh;
    const double s = contentScale();
    auto toScreen = [&](const glm::dvec2& q) {
      const glm::dvec2 px = view_.meshToPixel(q, int(r.width), int(r.height));
      return ImVec2(float(area.min.x + px.x / s), float(area.min.y + px.y / s));
    };
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    const ImVec2 from = toScreen(snapshot_->movedFrom), to = toScreen(snapshot_->movedTo);
    dl->AddCircle(from, 6.0f, IM_COL32(120, 120, 120, 255), 16, 2.0f);
    dl->AddLine(from, to, IM_COL32(220, 20, 60, 255), 2.0f);
    dl->AddCircleFilled(to, 5.0f, IM_COL32(220, 20, 60, 255));
    char label[64];
    std::snprintf(label, sizeof label, "vertex %d (%d done)", snapshot_->movedVertex,
                  snapshot_->verticesDone);
    dl->AddText(ImVec2(to.x + 8.0f, to.y - 8.0f), IM_COL32(20, 20, 20, 255), label);
  }

  void apply(const ui::UiCommands& commands) {
    for (const ui::UiCommand& c : commands.list) {
      try {
        std::visit([&](const auto& cmd) { applyOne(cmd); }, c);
      } catch (const std::exception& e) {
        say(e.what(), true);
      }
    }
    if (!dropped_.empty()) {
      const std::string path = std::exchange(dropped_, {});
      try {
        applyOne(ui::LoadFile{path});
      } catch (const std::exception& e) {
        say(e.what(), true);
      }
    }
  }

  void applyOne(const ui::Play&) { worker_.play(); }
  void applyOne(const ui::Pause&) { worker_.pause(); }
  void applyOne(const ui::Step& s) { worker_.step(s.n); }
  void applyOne(const ui::StepVertex&) { worker_.stepVertex(); }
  void applyOne(const ui::Reset&) { worker_.reset(); }
  void applyOne(const ui::SetOptions& o) { worker_.setOptions(o.options); }
  void applyOne(const ui::FitView&) { needFit_ = true; }
  void applyOne(const ui::Regenerate& r) {
    SceneOptions scene;
    scene.random = r.spec.n;
    scene.domain = r.spec.domain;
    scene.seed = r.spec.seed;
    load(loadScene(scene));
  }
  void applyOne(const ui::LoadFile& f) {
    SceneOptions scene;
    scene.in = f.path;
    load(loadScene(scene));
  }
  void applyOne(const ui::Screenshot& s) { saveScreenshot(s.scale, s.withPanels, timestampedName()); }
  void applyOne(const ui::ExportMesh& e) {
    if (!snapshot_)
      return;
    writeMesh2(meshOfSnapshot(*snapshot_), e.path);
    say("mesh of iteration " + std::to_string(snapshot_->iteration) + " saved to " + absolute(e.path), false);
  }
  void applyOne(const ui::ExportHistory& e) {
    std::string csv = "iteration,energy,max_displacement,flips,seconds\n";
    char line[160];
    std::snprintf(line, sizeof line, "0,%.17g,0,0,0\n", status_.initialEnergy);
    csv += line;
    for (const auto& h : history_) {
      std::snprintf(line, sizeof line, "%d,%.17g,%.17g,%zu,%.6f\n", h.iteration, h.energy, h.maxDisplacement,
                    h.flips, h.seconds);
      csv += line;
    }
    writeTextAtomically(e.path, csv);
    say("history saved to " + absolute(e.path), false);
  }

  void load(SceneMesh scene) {
    worker_.load(scene.mesh);
    renderer_.invalidate();
    needFit_ = true;
    panels_.view.selectedTriangle = -1;
    std::string title = "vdt - " + scene.description;
    glfwSetWindowTitle(window_, title.c_str());
    say("loaded " + scene.description +
            (scene.duplicates ? " (" + std::to_string(scene.duplicates) + " duplicates merged)" : ""),
        false);
  }

  // A PNG of this frame: the mesh view alone, or the whole window with its
  // panels, at `scale` times the window's size (rendered offscreen).
  void saveScreenshot(int scale, bool withPanels, const std::string& path) {
    int fbw = 0, fbh = 0;
    glfwGetFramebufferSize(window_, &fbw, &fbh);
    render::Image image;
    if (!withPanels) {
      const render::PixelRect r = meshRect(scale);
      render::Framebuffer target(int(r.width), int(r.height));
      // Draw into a target whose origin is the mesh area's.
      const ui::PanelRect saved = panels_.layout.mesh;
      panels_.layout.mesh.max.x -= saved.min.x;
      panels_.layout.mesh.max.y -= saved.min.y;
      panels_.layout.mesh.min = ImVec2(0, 0);
      target.bind();
      glClearColor(1, 1, 1, 1);
      glClear(GL_COLOR_BUFFER_BIT);
      drawMeshInto(target.id(), scale, target.width(), target.height());
      panels_.layout.mesh = saved;
      target.bind();
      image = render::readPixels(target.width(), target.height());
    } else {
      const int w = fbw * scale, h = fbh * scale;
      render::Framebuffer target(w, h);
      target.bind();
      const glm::vec4 bg = style().background;
      glClearColor(bg.r, bg.g, bg.b, bg.a);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      drawMeshInto(target.id(), scale, w, h);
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

  static std::string absolute(const std::string& path) {
    std::error_code ec;
    const auto p = std::filesystem::absolute(path, ec);
    return ec ? path : p.string();
  }

  void say(const std::string& text, bool error) {
    message_ = text;
    messageIsError_ = error;
    (error ? std::cerr : std::cout) << (error ? "vdt: error: " : "vdt: ") << text << "\n";
  }

  GLFWwindow* window_;
  ViewerOptions options_;
  OptimizationWorker2 worker_;
  render::MeshRenderer2 renderer_;
  std::optional<render::Framebuffer> meshFbo_;
  render::View2 view_;
  bool needFit_ = true;
  ui::PanelState panels_;
  SnapshotPtr2 snapshot_;
  WorkerStatus2 status_;
  std::vector<IterationSummary2> history_;
  std::string message_;
  bool messageIsError_ = false;
  std::string dropped_;
  double scroll_ = 0.0;
  bool dragging_ = false;
  glm::dvec2 pressAt_{0.0};
};

} // namespace

int runViewer(const ViewerOptions& options) {
  if (sceneDimension(options.scene) == 3) // a 3D file, --dim 3 or a 3D domain
    return runViewer3(options);
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) {
    std::cerr << kNoDisplay;
    return 2;
  }
  glfwSetErrorCallback([](int, const char* text) { std::cerr << "vdt: GLFW: " << text << "\n"; });
  if (!glfwInit()) {
    std::cerr << kNoDisplay;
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
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr; // the default layout every time, no file left behind
    ImGui::StyleColorsDark();
    // The scroll callback is installed by the Viewer and chains to the
    // backend's; the others are the backend's own.
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    {
      Viewer viewer(window, options);
      viewer.loadInitialScene();
      code = viewer.run();
    } // GL objects and the worker go before the context
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  } catch (const InputError& e) {
    std::cerr << "vdt: error: " << e.what() << "\n";
    code = 2;
  } catch (const std::exception& e) {
    std::cerr << "vdt: internal error: " << e.what() << "\n";
    code = 1;
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  return code;
}

} // namespace vdt
