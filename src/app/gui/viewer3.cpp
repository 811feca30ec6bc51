#include "app/gui/viewer3.h"
#include "app/gui/worker_session.h"

#include <imgui.h>

#include "core/base/atomic_file.h"
#include "core/base/errors.h"
#include "core/io/mesh_io3.h"
#include "core/tet/tet_numbering.h"
#include "optim/energy/tet_energy.h"
#include "optim/worker/worker3.h"
#include "render/draw/mesh_renderer3.h"
#include "render/view/pick3.h"
#include "ui/panels/panels3.h"
#include "ui/widgets/pointer_gesture.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace vdt {
namespace {} // namespace

const char* const kNoDisplay3 =
    "vdt: no display: the visualiser needs a window (DISPLAY is not set or cannot be opened).\n"
    "Headless, the same pictures and results come from:\n"
    "  vdt render --random 1000 --dim 3 --out mesh.png\n"
    "  vdt optimize --random 1000 --dim 3 --out result/   (before.png, after.png, stats.json)\n"
    "or run the window under a virtual display: xvfb-run -a vdt gui --dim 3\n";

namespace {

// The camera's starting angles (those of vdt render).
constexpr double kDefaultYawDeg = 30.0;
constexpr double kDefaultPitchDeg = 20.0;
constexpr double kOrbitDegPerPixel = 0.4;

class Viewer3 : public WorkerSession<OptimizationWorker3> {
public:
  Viewer3(GLFWwindow* window, const ViewerOptions& options) : WorkerSession(window, options) {
    panels_.optimiser.options = worker_.options();
    // At 10^5 tets a new state's triangles take tens of milliseconds: built
    // beside the UI thread, so orbiting stays smooth while the mesh changes.
    renderer_.buildInBackground(true);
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
    panels_.optimiser.perFrame = options_.perFrame;
    if (options_.play)
      applyOne(ui::Play{options_.perFrame});
  }

private:
  void update() override {
    fetchWorkerState();
    // A new scene (or a rebuilt one with fewer tets) may not have the
    // inspected index any more.
    const int selected = panels_.view.selectedTet;
    if (snapshot_ && selected >= 0 && std::size_t(selected) >= snapshot_->mesh->tets.size())
      panels_.view.selectedTet = -1;
    upload();
  }

  void buildUi() override {
    ui::PanelInputs3 in{snapshot_, status_, history_, message_, messageIsError_, renderer_.visibleTets()};
    commands_.clear();
    ui::drawPanels(in, panels_, commands_);
    handleMouse();
    upload(); // the panels may have changed what is coloured by
    drawSelection();
    drawVertexStep();
  }

  void applyCommands() override {
    applyEach(commands_, [&](const auto& cmd) { applyOne(cmd); });
  }

  bool idle() const override { return WorkerSession::idle() && !dragging() && !renderer_.geometryPending(); }
  void beforeScreenshot() override { renderer_.finishGeometry(style().geometry); }
  // For a scripted run's last line: the camera and the inspected tet too.
  std::string shownState() const override {
    char camera[64];
    std::snprintf(camera, sizeof camera, ", camera yaw %.1f pitch %.1f", view_.yawDeg, view_.pitchDeg);
    std::string s = WorkerSession::shownState() + camera;
    if (panels_.view.selectedTet >= 0)
      s += ", tet " + std::to_string(panels_.view.selectedTet) + " inspected";
    return s;
  }
  const ui::PanelRect& meshArea() const override { return panels_.layout.mesh; }
  glm::vec4 background() const override { return style().background; }

  // Hands the renderer what changed since the last frame: the snapshot's
  // mesh and neighbours (shared, not copied) when it changed, else the
  // values when another quantity is coloured by.
  void upload() {
    if (!snapshot_)
      return;
    const ui::ColourBy3 colour = panels_.view.colourBy;
    const std::vector<double>& values = ui::colourValues3(*snapshot_->values, colour);
    if (!uploaded_ || snapshot_->mesh != uploaded_->mesh)
      renderer_.setMesh(snapshot_->mesh, snapshot_->neighbours, values);
    else if (snapshot_->values != uploaded_->values || colour != uploadedColour_)
      renderer_.setValues(values);
    uploaded_ = snapshot_;
    uploadedColour_ = colour;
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
    s.quantityName = ui::colourByName3(v.colourBy);
    s.autoRange = false;
    s.rangeLo = 0.0;
    s.rangeHi = ui::colourByMax3(v.colourBy);
    s.showEdges = v.wireframe;
    s.showLegend = v.showLegend;
    s.uiScale = static_cast<float>(contentScale() * scale);
    s.title = frameTitle();
    return s;
  }

  void fit(double yawDeg, double pitchDeg) {
    const render::PixelRect r = meshRect(1.0);
    if (r.width < 16 || r.height < 16)
      return;
    view_ = render::fitView3(renderer_.bounds(), style(), int(r.width), int(r.height), yawDeg, pitchDeg);
    needFit_ = false;
  }

  void drawMesh(double scale, int w, int h) override {
    if (needFit_ && scale == 1.0)
      fit(view_.yawDeg, view_.pitchDeg);
    // The perspective depends only on the aspect ratio: the same view at
    // any scale; the text and lines grow with uiScale.
    renderer_.draw(view_, style(scale), w, h);
  }

  bool dragging() const { return gesture_.active(); }

  // Left drag orbits, right or middle drag pans, a left click picks a tet
  // (ui/widgets/pointer_gesture.h tells them apart), the wheel zooms.
  void handleMouse() {
    const ImGuiIO& io = ImGui::GetIO();
    const double wheel = takeScroll();
    if (!snapshot_) {
      gesture_.cancel();
      return;
    }
    const glm::dvec2 at(double(io.MousePos.x), double(io.MousePos.y));
    if (gesture_.active()) {
      // A drag that began on the mesh goes on over the panels.
      const int button = gesture_.button();
      const ui::PointerGesture::Step step = gesture_.update(at, ImGui::IsMouseDown(button));
      const double s = contentScale();
      if (button == 0)
        view_.orbit(-step.drag.x * kOrbitDegPerPixel, step.drag.y * kOrbitDegPerPixel);
      else
        view_.pan(step.drag * s, int(meshRect(1.0).height));
      if (step.click && button == 0)
        pick(io.MousePos);
      return;
    }
    if (io.WantCaptureMouse || !cursorInMeshArea())
      return;
    if (wheel != 0.0)
      view_.zoom(std::pow(1.15, wheel));
    for (int b : {0, 1, 2})
      if (ImGui::IsMouseClicked(b)) {
        gesture_.press(b, at);
        break;
      }
  }

  // The mesh view's pixel under a window position: where the renderer drew
  // it (the offscreen target is blitted at meshRect's corner).
  glm::dvec2 toPixel(const ImVec2& at) const {
    const render::PixelRect r = meshRect(1.0);
    const double s = contentScale();
    return {double(at.x) * s - r.x, double(at.y) * s - r.y};
  }
  // A mesh point in window coordinates, where the overlays are drawn;
  // inFront is false for a point behind the eye (the position is then
  // meaningless).
  ImVec2 toScreen(const glm::dvec3& q, bool& inFront) const {
    const render::PixelRect r = meshRect(1.0);
    const double s = contentScale();
    const glm::dvec3 p = view_.project(q, int(r.width), int(r.height));
    inFront = p.z > 0.0;
    return ImVec2(float((r.x + p.x) / s), float((r.y + p.y) / s));
  }

  // The tet under a click, for the inspector: the one drawn there, with the
  // slice, filter and shrink as drawn; the background clears the selection.
  void pick(const ImVec2& at) {
    const render::PixelRect r = meshRect(1.0);
    if (r.width < 16 || r.height < 16)
      return;
    const std::vector<double>& values = ui::colourValues3(*snapshot_->values, panels_.view.colourBy);
    panels_.view.selectedTet =
        render::pickTetAtPixel(*snapshot_->mesh, values, style().geometry, renderer_.bounds(), view_,
                               toPixel(at), int(r.width), int(r.height));
  }

  // The inspected tet over the mesh view: its true (unshrunk) edges, its
  // vertices numbered as in the inspector, and the energy gradient at each
  // vertex as an arrow, scaled so the longest is 40% of the tet's longest
  // edge. Drawn over everything, so a typed tet hidden by the slice shows too.
  // The thesis scheme's last vertex step: the edges of the vertex's star
  // after its flips, where it was (ring) and is (dot), and its number.
  void drawVertexStep() {
    if (!snapshot_ || snapshot_->vertexStep.vertex == VertexStep3::kNone)
      return;
    const VertexStep3& step = snapshot_->vertexStep;
    const TetMesh& m = *snapshot_->mesh;
    if (starOf_ != snapshot_) {
      star_.clear();
      for (std::size_t t = 0; t < m.tets.size(); ++t)
        if (std::find(m.tets[t].begin(), m.tets[t].end(), step.vertex) != m.tets[t].end())
          star_.push_back(t);
      starOf_ = snapshot_;
    }
    const ui::PanelRect& area = panels_.layout.mesh;
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    dl->PushClipRect(area.min, area.max, true);
    for (std::size_t t : star_)
      for (const auto& e : kEdgeVertex) {
        bool frontA = false, frontB = false;
        const ImVec2 a = toScreen(m.points[m.tets[t][std::size_t(e[0])]], frontA);
        const ImVec2 b = toScreen(m.points[m.tets[t][std::size_t(e[1])]], frontB);
        if (frontA && frontB)
          dl->AddLine(a, b, IM_COL32(220, 20, 60, 200), 1.5f);
      }
    bool frontFrom = false, frontTo = false;
    const ImVec2 from = toScreen(step.from, frontFrom), to = toScreen(step.to, frontTo);
    if (frontFrom && frontTo) {
      dl->AddCircle(from, 7.0f, IM_COL32(40, 40, 40, 255), 16, 2.0f);
      dl->AddLine(from, to, IM_COL32(220, 20, 60, 255), 2.0f);
      dl->AddCircleFilled(to, 5.0f, IM_COL32(220, 20, 60, 255));
      char label[96];
      std::snprintf(label, sizeof label, "vertex %u (%zu done)%s", step.vertex, snapshot_->verticesDone,
                    step.moved ? "" : ", not moved");
      // White on a dark shadow, as the inspector's numbers: readable on every colour.
      const ImVec2 at(to.x + 9.0f, to.y - 9.0f);
      dl->AddText(ImVec2(at.x + 1.0f, at.y + 1.0f), IM_COL32(0, 0, 0, 255), label);
      dl->AddText(at, IM_COL32(255, 255, 255, 255), label);
    }
    dl->PopClipRect();
  }

  void drawSelection() {
    const int t = panels_.view.selectedTet;
    if (!snapshot_ || t < 0 || std::size_t(t) >= snapshot_->mesh->tets.size())
      return;
    const TetMesh& m = *snapshot_->mesh;
    const auto& tet = m.tets[std::size_t(t)];
    std::array<glm::dvec3, 4> p;
    std::array<ImVec2, 4> q;
    for (std::size_t i = 0; i < 4; ++i) {
      if (tet[i] >= m.points.size())
        return;
      p[i] = m.points[tet[i]];
      bool inFront = false;
      q[i] = toScreen(p[i], inFront);
      if (!inFront)
        return;
    }
    const ui::PanelRect& area = panels_.layout.mesh;
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    dl->PushClipRect(area.min, area.max, true);
    const ImU32 outline = IM_COL32(0, 0, 0, 230), edge = IM_COL32(255, 200, 0, 255);
    for (const auto& e : kEdgeVertex)
      dl->AddLine(q[std::size_t(e[0])], q[std::size_t(e[1])], outline, 5.0f);
    for (const auto& e : kEdgeVertex)
      dl->AddLine(q[std::size_t(e[0])], q[std::size_t(e[1])], edge, 2.5f);
    if (panels_.view.showGradients)
      drawGradientArrows(p, q, dl);
    for (std::size_t i = 0; i < 4; ++i) {
      dl->AddCircleFilled(q[i], 4.5f, outline);
      dl->AddCircleFilled(q[i], 3.0f, edge);
      const char label[2] = {char('0' + i), 0};
      // White on a dark shadow: readable on every colour of the map.
      dl->AddText(ImVec2(q[i].x + 7.0f, q[i].y - 15.0f), outline, label);
      dl->AddText(ImVec2(q[i].x + 6.0f, q[i].y - 16.0f), IM_COL32(255, 255, 255, 255), label);
    }
    dl->PopClipRect();
  }

  void drawGradientArrows(const std::array<glm::dvec3, 4>& p, const std::array<ImVec2, 4>& q,
                          ImDrawList* dl) {
    const TetEnergyGradient g = tetEnergyGradient(p[0], p[1], p[2], p[3]);
    double longestEdge = 0.0, longestGrad = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
      for (std::size_t j = i + 1; j < 4; ++j)
        longestEdge = std::max(longestEdge, glm::length(p[j] - p[i]));
      longestGrad = std::max(longestGrad, glm::length(g.grad[i]));
    }
    if (!(longestGrad > 0.0))
      return;
    const ImU32 colour = IM_COL32(220, 20, 60, 255);
    for (std::size_t i = 0; i < 4; ++i) {
      bool inFront = false;
      const ImVec2 a = q[i], b = toScreen(p[i] + g.grad[i] * (0.4 * longestEdge / longestGrad), inFront);
      if (!inFront)
        continue;
      dl->AddLine(a, b, colour, 2.5f);
      const glm::dvec2 d(double(b.x - a.x), double(b.y - a.y));
      const double len = glm::length(d);
      if (len < 4.0)
        continue; // along the line of sight: no direction to show
      const glm::dvec2 u = d / len, n(-u.y, u.x);
      auto at = [&](double back, double side) {
        return ImVec2(float(double(b.x) - u.x * back + n.x * side),
                      float(double(b.y) - u.y * back + n.y * side));
      };
      dl->AddTriangleFilled(b, at(10, 5), at(10, -5), colour);
    }
  }

  using WorkerSession::applyOne;
  void applyOne(const ui::SetOptions3& o) { worker_.setOptions(o.options); }
  void applyOne(const ui::StepVertex&) { worker_.stepVertex(); }
  void applyOne(const ui::FitView&) { fit(view_.yawDeg, view_.pitchDeg); }
  void applyOne(const ui::ResetView3&) { fit(kDefaultYawDeg, kDefaultPitchDeg); }
  void applyOne(const ui::Orbit3& o) { view_.orbit(o.yawDeg, o.pitchDeg); }
  void applyOne(const ui::Regenerate& r) {
    SceneOptions scene;
    scene.random = r.spec.n;
    scene.domain = r.spec.domain;
    scene.seed = r.spec.seed;
    if (sceneDimension(scene.domain) != 3)
      return switchTo(scene); // the 2D view opens in this window
    scene.dim = 3;
    load(loadScene3(scene));
  }
  void applyOne(const ui::LoadFile& f) {
    SceneOptions scene;
    scene.in = f.path;
    if (sceneDimension(scene) != 3)
      return switchTo(scene);
    load(loadScene3(scene));
  }
  void applyOne(const ui::Screenshot& s) { saveScreenshot(s); }
  void applyOne(const ui::ExportMesh& e) {
    if (!snapshot_)
      return;
    writeMesh3(e.path, *snapshot_->mesh);
    saySaved("mesh of iteration " + std::to_string(snapshot_->iteration), e.path);
  }

  void load(SceneMesh3 scene) {
    stopPacing();
    worker_.load(std::move(scene.mesh));
    needFit_ = true;
    panels_.view.selectedTet = -1;
    announceLoaded(scene.description, scene.duplicates);
  }

  render::MeshRenderer3 renderer_;
  render::View3 view_;
  bool needFit_ = true;
  ui::PanelState3 panels_;
  SnapshotPtr3 uploaded_; // what the renderer holds
  ui::ColourBy3 uploadedColour_ = ui::ColourBy3::MinDihedral;
  ui::UiCommands3 commands_;      // of the frame drawn last
  ui::PointerGesture gesture_;    // the press on the mesh in progress, window coordinates
  SnapshotPtr3 starOf_;           // the snapshot whose vertex step star_ holds
  std::vector<std::size_t> star_; // tets around that step's vertex
};

} // namespace

ViewEnd runView3(GLFWwindow* window, const ViewerOptions& options) {
  return runSession<Viewer3>(window, options);
}

} // namespace vdt
