#include "app/gui/viewer.h"
#include "app/gui/viewer3.h"
#include "app/gui/worker_session.h"

#include <imgui.h>

#include "core/base/atomic_file.h"
#include "core/exact/predicates.h"
#include "core/io/mesh_io2.h"
#include "core/points/scenes.h"
#include "optim/energy/triangle_energy.h"
#include "optim/worker/worker2.h"
#include "render/draw/mesh_renderer2.h"
#include "render/view/picture_layout.h"
#include "ui/panels/panels2.h"
#include "ui/widgets/pointer_gesture.h"

#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

namespace vdt {
namespace {

constexpr const char* kNoDisplay2 =
    "vdt: no display: the visualiser needs a window (DISPLAY is not set or cannot be opened).\n"
    "Headless, the same pictures and results come from:\n"
    "  vdt render --random 1000 --domain disk-ring --out mesh.png\n"
    "  vdt optimize --random 1000 --domain disk-ring --out result/   (before.png, after.png, stats.json)\n"
    "or run the window under a virtual display: xvfb-run -a vdt\n";

Mesh2 meshOfSnapshot(const Snapshot2& s) {
  Mesh2 m;
  for (const auto& p : s.positions)
    m.add_vertex({p.x, p.y, 0.0});
  for (const auto& t : s.triangles)
    m.add_face(Mesh2::VertexHandle(int(t[0])), Mesh2::VertexHandle(int(t[1])),
               Mesh2::VertexHandle(int(t[2])));
  return m;
}

class Viewer2 : public WorkerSession<OptimizationWorker2> {
public:
  Viewer2(GLFWwindow* window, const ViewerOptions& options) : WorkerSession(window, options) {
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
    load(loadScene2(scene));
    panels_.optimiser.perFrame = options_.perFrame;
    if (options_.play)
      applyOne(ui::Play{options_.perFrame});
  }

private:
  void update() override {
    fetchWorkerState();
    if (snapshot_)
      renderer_.update(*snapshot_);
  }

  void buildUi() override {
    ui::PanelInputs2 in{snapshot_, status_, history_, message_, messageIsError_};
    commands_.clear();
    ui::drawPanels(in, panels_, commands_);
    handleMouse();
    drawGradientArrows();
    drawVertexStep();
  }

  void applyCommands() override {
    applyEach(commands_, [&](const auto& cmd) { applyOne(cmd); });
  }

  const ui::PanelRect& meshArea() const override { return panels_.layout.mesh; }
  glm::vec4 background() const override { return style().background; }
  // For a scripted run's last line: the view and the inspected triangle too.
  std::string shownState() const override {
    char view[96];
    std::snprintf(view, sizeof view, ", view centre (%.4g, %.4g)", view_.center.x, view_.center.y);
    std::string s = WorkerSession::shownState() + view;
    if (panels_.view.selectedTriangle >= 0)
      s += ", triangle " + std::to_string(panels_.view.selectedTriangle) + " inspected";
    return s;
  }

  render::Style2 style(double scale = 1.0) const {
    render::Style2 s;
    const ui::ViewSettings2& v = panels_.view;
    s.quantity = static_cast<render::Quantity2>(v.colourBy);
    s.showEdges = v.showEdges;
    s.showFixed = v.showFixed;
    s.showFlipped = v.showFlipped;
    s.showLegend = v.showLegend;
    s.highlightTriangle = v.selectedTriangle;
    s.uiScale = static_cast<float>(contentScale() * scale);
    s.title = frameTitle();
    return s;
  }

  void drawMesh(double scale, int w, int h) override {
    if (needFit_ && scale == 1.0) {
      view_ = render::fitView2(renderer_.bounds(), style(), w, h);
      needFit_ = false;
    }
    renderer_.draw(scale == 1.0 ? view_ : view_.scaled(scale), style(scale), w, h);
  }

  // A drag pans, a click picks a triangle (ui/widgets/pointer_gesture.h tells them
  // apart), the wheel zooms about the cursor.
  void handleMouse() {
    const ImGuiIO& io = ImGui::GetIO();
    const double wheel = takeScroll();
    if (!snapshot_) {
      gesture_.cancel();
      return;
    }
    const ui::PanelRect& area = panels_.layout.mesh;
    const double s = contentScale();
    const glm::dvec2 at(double(io.MousePos.x), double(io.MousePos.y));
    const glm::dvec2 cursor = (at - glm::dvec2(area.min.x, area.min.y)) * s; // mesh-view pixels
    const render::PixelRect r = meshRect(1.0);
    if (gesture_.active()) {
      // A drag that began on the mesh goes on over the panels.
      const ui::PointerGesture::Step step = gesture_.update(at, ImGui::IsMouseDown(0));
      view_.panPixels(step.drag * s);
      if (step.click)
        pick(view_.pixelToMesh(cursor, int(r.width), int(r.height)));
      return;
    }
    if (io.WantCaptureMouse || !cursorInMeshArea())
      return;
    if (wheel != 0.0)
      view_.zoomAbout(cursor, std::pow(1.15, wheel), int(r.width), int(r.height));
    if (ImGui::IsMouseClicked(0))
      gesture_.press(0, at);
  }

  // A mesh point in window coordinates, where the overlays are drawn.
  ImVec2 toScreen(const glm::dvec2& q) const {
    const render::PixelRect r = meshRect(1.0);
    const ui::PanelRect& area = panels_.layout.mesh;
    const double s = contentScale();
    const glm::dvec2 px = view_.meshToPixel(q, int(r.width), int(r.height));
    return ImVec2(float(area.min.x + px.x / s), float(area.min.y + px.y / s));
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
    if (!snapshot_ || snapshot_->vertexStep.vertex == VertexStep2::kNone)
      return;
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    const ImVec2 from = toScreen(snapshot_->vertexStep.from), to = toScreen(snapshot_->vertexStep.to);
    dl->AddCircle(from, 6.0f, IM_COL32(120, 120, 120, 255), 16, 2.0f);
    dl->AddLine(from, to, IM_COL32(220, 20, 60, 255), 2.0f);
    dl->AddCircleFilled(to, 5.0f, IM_COL32(220, 20, 60, 255));
    char label[64];
    std::snprintf(label, sizeof label, "vertex %u (%zu done)", snapshot_->vertexStep.vertex,
                  snapshot_->verticesDone);
    dl->AddText(ImVec2(to.x + 8.0f, to.y - 8.0f), IM_COL32(20, 20, 20, 255), label);
  }

  using WorkerSession::applyOne;
  void applyOne(const ui::StepVertex&) { worker_.stepVertex(); }
  void applyOne(const ui::SetOptions2& o) { worker_.setOptions(o.options); }
  void applyOne(const ui::FitView&) { needFit_ = true; }
  void applyOne(const ui::Regenerate& r) {
    SceneOptions scene;
    scene.random = r.spec.n;
    scene.domain = r.spec.domain;
    scene.seed = r.spec.seed;
    if (sceneDimension(scene.domain) == 3)
      return switchTo(scene); // the 3D view opens in this window
    load(loadScene2(scene));
  }
  void applyOne(const ui::LoadFile& f) {
    SceneOptions scene;
    scene.in = f.path;
    if (sceneDimension(scene) == 3)
      return switchTo(scene);
    load(loadScene2(scene));
  }
  void applyOne(const ui::Screenshot& s) { saveScreenshot(s); }
  void applyOne(const ui::ExportMesh& e) {
    if (!snapshot_)
      return;
    writeMesh2(e.path, meshOfSnapshot(*snapshot_));
    saySaved("mesh of iteration " + std::to_string(snapshot_->iteration), e.path);
  }

  void load(SceneMesh2 scene) {
    stopPacing();
    worker_.load(scene.mesh);
    renderer_.invalidate();
    needFit_ = true;
    panels_.view.selectedTriangle = -1;
    announceLoaded(scene.description, scene.duplicates);
  }

  render::MeshRenderer2 renderer_;
  render::View2 view_;
  bool needFit_ = true;
  ui::PanelState2 panels_;
  ui::UiCommands2 commands_;   // of the frame drawn last
  ui::PointerGesture gesture_; // the press on the mesh in progress, window coordinates
};

} // namespace

ViewEnd runView2(GLFWwindow* window, const ViewerOptions& options) {
  return runSession<Viewer2>(window, options);
}

int runViewer(const ViewerOptions& options) {
  const bool threeD = sceneDimension(options.scene) == 3; // a 3D file, --dim 3 or a 3D domain
  return runInWindow(options, threeD ? kNoDisplay3 : kNoDisplay2, [&](GLFWwindow* window) {
    ViewerOptions o = options;
    for (;;) {
      const ViewEnd end = sceneDimension(o.scene) == 3 ? runView3(window, o) : runView2(window, o);
      if (!end.next)
        return end.code;
      // The other view, in the same window: a scripted run's frames go on
      // counting, and the new scene starts paused.
      o.scene = *end.next;
      o.play = false;
      if (o.frames > 0)
        o.frames = std::max(1, o.frames - end.frames);
    }
  });
}

} // namespace vdt
