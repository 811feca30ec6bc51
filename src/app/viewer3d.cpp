#include "viewer3d.h"

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/mesh_io3d.h"
#include "optim/worker3d.h"
#include "render/framebuffer.h"
#include "render/gl_loader.h"
#include "render/image.h"
#include "render/mesh_renderer3.h"
#include "ui/panels3d.h"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <optional>

namespace vdt {
namespace {

constexpr const char* kNoDisplay3 =
    "vdt: no display: the visualiser needs a window (DISPLAY is not set or cannot be opened).\n"
    "Headless, the same pictures and results come from:\n"
    "  vdt render --random 1000 --dim 3 --out mesh.png\n"
    "  vdt optimize --random 1000 --dim 3 --out result/   (before.png, after.png, stats.json)\n"
    "or run the window under a virtual display: xvfb-run -a vdt gui --dim 3\n";

// The camera's starting angles (those of vdt render).
constexpr double kDefaultYawDeg = 30.0;
constexpr double kDefaultPitchDeg = 20.0;
constexpr double kOrbitDegPerPixel = 0.4;

std::string timestampedName() {
  const std::time_t t = std::time(nullptr);
  char name[64];
  std::strftime(name, sizeof name, "vdt_%Y%m%d_%H%M%S.png", std::localtime(&t));
  return name;
}

class Viewer3 {
public:
  Viewer3(GLFWwindow* window, const ViewerOptions& options) : window_(window), options_(options) {
    glfwSetWindowUserPointer(window_, this);
    glfwSetDropCallback(window_, [](GLFWwindow* w, int count, const char** paths) {
      if (count > 0)
        static_cast<Viewer3*>(glfwGetWindowUserPointer(w))->dropped_ = paths[0];
    });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double dx, double dy) {
      ImGui_ImplGlfw_ScrollCallback(w, dx, dy); // the backend's own, chained
      static_cast<Viewer3*>(glfwGetWindowUserPointer(w))->scroll_ += dy;
    });
    panels_.optimiser.options = worker_.options();
  }

  void loadInitialScene() {
    SceneOptions scene = options_.scene;
    if (scene.in.empty() && scene.random == 0)
      scene.random = 1000;
    if (scene.in.empty()) {
      if (scene.domain.empty())
        scene.domain = "cube";
      panels_.scene.spec = {scene.domain, scene.random, scene.seed};
    }
    load(loadScene3(scene));
    if (options_.play)
      worker_.play();
  }

  int run() {
    for (int frame = 0; !glfwWindowShouldClose(window_); ++frame) {
      const ui::UiCommands3 commands = drawFrame();
      if (options_.frames > 0 && frame + 1 >= options_.frames) {
        if (!options_.screenshot.empty())
          saveScreenshot(options_.screenshotScale, options_.screenshotPanels, options_.screenshot);
        break;
      }
      apply(commands);
      glfwSwapBuffers(window_);
      if (worker_.status().idle && !dragging())
        glfwWaitEventsTimeout(0.1);
      else
        glfwPollEvents();
    }
    return 0;
  }

private:
  ui::UiCommands3 drawFrame() {
    snapshot_ = worker_.latest();
    status_ = worker_.status();
    history_ = worker_.history();
    upload();

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    ui::PanelInputs3 in{snapshot_, status_, history_, message_, messageIsError_, renderer_.visibleTets()};
    ui::UiCommands3 commands;
    ui::drawPanels3(in, panels_, commands);
    handleMouse();
    ImGui::Render();
    upload(); // the panels may have changed what is coloured by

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

  // Hands the renderer what changed since the last frame: the whole mesh
  // when the tets changed, else the positions and the values.
  void upload() {
    if (!snapshot_)
      return;
    const ui::ColourBy3 colour = panels_.view.colourBy;
    const std::vector<double>& values = ui::colourValues(*snapshot_->values, colour);
    if (snapshot_ == uploaded_) {
      if (colour != uploadedColour_)
        renderer_.setValues(values);
    } else if (!uploaded_ || snapshot_->connectivityVersion != uploaded_->connectivityVersion ||
               snapshot_->mesh->points.size() != uploaded_->mesh->points.size()) {
      renderer_.setMesh(*snapshot_->mesh, values);
    } else {
      if (snapshot_->positionsVersion != uploaded_->positionsVersion)
        renderer_.setPositions(snapshot_->mesh->points);
      renderer_.setValues(values);
    }
    uploaded_ = snapshot_;
    uploadedColour_ = colour;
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

  render::Style3 style(double scale = 1.0) const {
    render::Style3 s;
    const ui::ViewSettings3& v = panels_.view;
    s.geometry.shrink = double(v.shrink);
    s.geometry.slice.enabled = v.slice;
    s.geometry.slice.normal = glm::dvec3(v.sliceAxis == 0, v.sliceAxis == 1, v.sliceAxis == 2);
    s.geometry.slice.position = double(v.slicePosition);
    s.geometry.filter.enabled = v.filter;
    s.geometry.filter.threshold = double(v.threshold());
    s.geometry.filter.showBelow = true; // every quantity here is worse when smaller
    s.quantityName = ui::colourByName(v.colourBy);
    s.autoRange = false;
    s.rangeLo = 0.0;
    s.rangeHi = ui::colourByMax(v.colourBy);
    s.showEdges = v.wireframe;
    s.showLegend = v.showLegend;
    s.uiScale = static_cast<float>(contentScale() * scale);
    if (snapshot_) {
      char title[96];
      std::snprintf(title, sizeof title, "iteration %d   E = %.6f", snapshot_->iteration, snapshot_->energy);
      s.title = title;
    }
    return s;
  }

  void fit(double yawDeg, double pitchDeg) {
    const render::PixelRect r = meshRect(1.0);
    if (r.width < 16 || r.height < 16)
      return;
    view_ = render::fitView3(renderer_.bounds(), style(), int(r.width), int(r.height), yawDeg, pitchDeg);
    needFit_ = false;
  }

  // Draws the mesh view into the bound framebuffer `target` (0: the
  // window), whose height is targetH, at `scale` times the window.
  void drawMeshInto(GLuint target, double scale, int /*targetW*/, int targetH) {
    if (!snapshot_)
      return;
    const render::PixelRect r = meshRect(scale);
    const int w = int(r.width), h = int(r.height);
    if (w < 16 || h < 16)
      return;
    if (!meshFbo_ || meshFbo_->width() != w || meshFbo_->height() != h)
      meshFbo_.emplace(w, h);
    if (needFit_ && scale == 1.0)
      fit(view_.yawDeg, view_.pitchDeg);
    meshFbo_->bind();
    // The perspective depends only on the aspect ratio: the same view at
    // any scale; the text and lines grow with uiScale.
    renderer_.draw(view_, style(scale), w, h);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, meshFbo_->id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
    const int x0 = int(r.x), y0 = targetH - int(r.y) - h; // GL rows start at the bottom
    glBlitFramebuffer(0, 0, w, h, x0, y0, x0 + w, y0 + h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, target);
  }

  bool dragging() const { return dragButton_ >= 0; }

  void handleMouse() {
    const ImGuiIO& io = ImGui::GetIO();
    const double wheel = std::exchange(scroll_, 0.0);
    if (!snapshot_) {
      dragButton_ = -1;
      return;
    }
    const ui::PanelRect& area = panels_.layout.mesh;
    const bool inside = io.MousePos.x >= area.min.x && io.MousePos.x < area.max.x &&
                        io.MousePos.y >= area.min.y && io.MousePos.y < area.max.y;
    if (dragging()) {
      // A drag that began on the mesh goes on over the panels.
      if (!ImGui::IsMouseDown(dragButton_)) {
        dragButton_ = -1;
        return;
      }
      const double s = contentScale();
      const glm::dvec2 d(double(io.MouseDelta.x) * s, double(io.MouseDelta.y) * s);
      if (dragButton_ == 0)
        view_.orbit(-d.x * kOrbitDegPerPixel / s, d.y * kOrbitDegPerPixel / s);
      else
        view_.pan(d, int(meshRect(1.0).height));
      return;
    }
    if (io.WantCaptureMouse || !inside)
      return;
    if (wheel != 0.0)
      view_.zoom(std::pow(1.15, wheel));
    for (int b : {0, 1, 2})
      if (ImGui::IsMouseClicked(b)) {
        dragButton_ = b;
        break;
      }
  }

  void apply(const ui::UiCommands3& commands) {
    for (const ui::UiCommand3& c : commands.list) {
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
  void applyOne(const ui::Reset&) { worker_.reset(); }
  void applyOne(const ui::SetOptions3& o) { worker_.setOptions(o.options); }
  void applyOne(const ui::FitView&) { fit(view_.yawDeg, view_.pitchDeg); }
  void applyOne(const ui::ResetView3&) { fit(kDefaultYawDeg, kDefaultPitchDeg); }
  void applyOne(const ui::Orbit3& o) { view_.orbit(o.yawDeg, o.pitchDeg); }
  void applyOne(const ui::Regenerate& r) {
    SceneOptions scene;
    scene.random = r.spec.n;
    scene.domain = r.spec.domain;
    scene.seed = r.spec.seed;
    scene.dim = 3;
    load(loadScene3(scene));
  }
  void applyOne(const ui::LoadFile& f) {
    SceneOptions scene;
    scene.in = f.path;
    if (sceneDimension(scene) != 3)
      throw InputError(f.path + " is a 2D scene: open it with `vdt gui --in " + f.path + "`");
    load(loadScene3(scene));
  }
  void applyOne(const ui::Screenshot& s) { saveScreenshot(s.scale, s.withPanels, timestampedName()); }
  void applyOne(const ui::ExportMesh& e) {
    if (!snapshot_)
      return;
    writeTetMesh(e.path, *snapshot_->mesh);
    say("mesh of iteration " + std::to_string(snapshot_->iteration) + " saved to " + absolute(e.path), false);
  }
  void applyOne(const ui::ExportHistory& e) {
    std::string csv = "iteration,energy,max_displacement,flips,stuck_repairs,min_dihedral_deg,seconds\n";
    char line[200];
    std::snprintf(line, sizeof line, "0,%.17g,0,0,0,%.17g,0\n", status_.initialEnergy,
                  status_.initialMinDihedralDeg);
    csv += line;
    for (const auto& h : history_) {
      std::snprintf(line, sizeof line, "%d,%.17g,%.17g,%zu,%zu,%.17g,%.6f\n", h.iteration, h.energy,
                    h.maxDisplacement, h.flips, h.stuckRepairs, h.minDihedralDeg, h.seconds);
      csv += line;
    }
    writeTextAtomically(e.path, csv);
    say("history saved to " + absolute(e.path), false);
  }

  void load(SceneMesh3 scene) {
    worker_.load(std::move(scene.mesh));
    needFit_ = true;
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
  OptimizationWorker3 worker_;
  render::MeshRenderer3 renderer_;
  std::optional<render::Framebuffer> meshFbo_;
  render::View3 view_;
  bool needFit_ = true;
  ui::PanelState3 panels_;
  SnapshotPtr3 snapshot_;
  SnapshotPtr3 uploaded_; // what the renderer holds
  ui::ColourBy3 uploadedColour_ = ui::ColourBy3::MinDihedral;
  WorkerStatus3 status_;
  std::vector<IterationSummary3> history_;
  std::string message_;
  bool messageIsError_ = false;
  std::string dropped_;
  double scroll_ = 0.0;
  int dragButton_ = -1; // the mouse button of the drag in progress on the mesh
};

} // namespace

int runViewer3(const ViewerOptions& options) {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) {
    std::cerr << kNoDisplay3;
    return 2;
  }
  glfwSetErrorCallback([](int, const char* text) { std::cerr << "vdt: GLFW: " << text << "\n"; });
  if (!glfwInit()) {
    std::cerr << kNoDisplay3;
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
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    {
      Viewer3 viewer(window, options);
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
