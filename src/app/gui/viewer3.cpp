#include "app/gui/viewer3.h"
#include "app/gui/flip_marks3.h"
#include "app/gui/overlay_marks.h"
#include "app/gui/viewer_shell.h"

#include <imgui.h>

#include "core/base/atomic_file.h"
#include "core/base/errors.h"
#include "core/io/mesh_io3.h"
#include "core/tet/tet_numbering.h"
#include "optim/energy/tet_energy.h"
#include "optim/worker/worker3.h"
#include "render/draw/mesh_renderer3.h"
#include "render/view/pick3.h"
#include "render/view/tet_geometry3.h"
#include "ui/panels/panels3.h"
#include "ui/widgets/pointer_gesture.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>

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

// The 3D view: the orbit camera (left drag orbits, right or middle drag
// pans, the wheel zooms), the cut-away tet mesh, a click picks a tet as drawn.
class Viewer3 : public ViewerShell<Viewer3, OptimizationWorker3, ui::PanelState3, ui::UiCommands3> {
public:
  Viewer3(GLFWwindow* window, const ViewerOptions& options) : ViewerShell(window, options, 3, "tet") {}

private:
  int dragged_ = -1;          // the vertex under a Shift+drag, or -1
  glm::dvec3 dragFrom_{0.0};  // where it was when taken
  glm::dvec3 lastDrag_{0.0};  // where it was last sent
  glm::dvec2 dragPress_{0.0}; // the press, window coordinates
  friend ViewerShell;

  static void defaultScene(SceneOptions& scene) {
    if (scene.random == 0)
      scene.random = 1000;
    if (scene.domain.empty())
      scene.domain = "cube";
  }
  static SceneMesh3 loadScene(const SceneOptions& scene) { return loadScene3(scene); }

  void drawPanels() {
    ui::SplitInputs<3> split;
    ui::PanelInputs3 in{snapshot_,  status_,         history_,
                        message_,   messageIsError_, first_.renderer.visibleTets(),
                        &timeline_, &keyTaps_,       splitInputs(split)};
    split.shownElements = beside_ ? beside_->renderer.visibleTets() : 0;
    in.inspectedPane = inspectedPane_;
    ui::drawPanels(in, panels_, commands_);
  }
  void drawOverlays() {
    for (int pane = 0; pane < meshPanes(); ++pane)
      drawFlips(pane);
    drawSelection();
    drawVertexStep();
  }
  void loaded() {}
  void writeMesh(const std::string& path) {
    TetMesh shown = *snapshot_->mesh;
    toInputUnits(shown, scaleExponent_);
    writeMesh3(path, shown);
  }
  static int elementCount(const Snapshot3& s) { return s.mesh ? int(s.mesh->tets.size()) : 0; }
  int& selected() { return panels_.view.selectedTet; }
  glm::vec4 backgroundColour() const { return style().background; }
  std::string viewState() const {
    char camera[64];
    std::snprintf(camera, sizeof camera, ", camera yaw %.1f pitch %.1f", view_.yawDeg, view_.pitchDeg);
    return camera;
  }

  bool idle() const override {
    return ViewerShell::idle() && !first_.renderer.geometryPending() &&
           !(beside_ && beside_->renderer.geometryPending());
  }
  void beforeScreenshot() override {
    first_.renderer.finishGeometry(style().geometry);
    if (beside_)
      beside_->renderer.finishGeometry(style().geometry);
  }

  // A run's renderer and what it holds: the first run's, and the split
  // view's second run's while it is on.
  struct Pane {
    // At 10^5 tets a new state's triangles take tens of milliseconds: built
    // beside the UI thread, so orbiting stays smooth while the mesh changes.
    Pane() { renderer.buildInBackground(true); }
    render::MeshRenderer3 renderer;
    SnapshotPtr3 uploaded; // what the renderer holds
    ui::ColourBy3 colour = ui::ColourBy3::MinDihedral;
  };

  void uploadState() {
    upload(first_, snapshot_);
    if (!split_)
      beside_.reset();
    else if (split_->snapshot) {
      if (!beside_)
        beside_.emplace();
      upload(*beside_, split_->snapshot);
    }
  }
  // Hands the pane's renderer what changed since the last frame: the
  // snapshot's mesh and neighbours (shared, not copied) when it changed,
  // else the values when another quantity is coloured by.
  void upload(Pane& pane, const SnapshotPtr3& snapshot) {
    if (!snapshot)
      return;
    const ui::ColourBy3 colour = panels_.view.colourBy;
    const std::vector<double>& values = ui::colourValues3(*snapshot->values, colour);
    if (!pane.uploaded || snapshot->mesh != pane.uploaded->mesh)
      pane.renderer.setMesh(snapshot->mesh, snapshot->neighbours, values);
    else if (snapshot->values != pane.uploaded->values || colour != pane.colour)
      pane.renderer.setValues(values);
    pane.uploaded = snapshot;
    pane.colour = colour;
  }

  // `width`: the pane's, which the split view's titles are fitted to (0: none).
  render::Style3 style(double scale = 1.0, int pane = 0, int width = 0) const {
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
    // One colour bar for both halves of the split view, in the right one
    // (the range is fixed; the left keeps its empty column).
    s.showLegend = v.showLegend && pane == meshPanes() - 1;
    s.uiScale = static_cast<float>(contentScale() * scale * options_.uiScale);
    if (width > 0) {
      const render::UiMetrics m = render::uiMetrics3(s);
      s.title = frameTitle(pane, float(width) - 2.0f * m.margin, m.textScale);
    } else {
      s.title = frameTitle(pane);
    }
    return s;
  }

  void fit() { fitAt(view_.yawDeg, view_.pitchDeg); }
  void fitAt(double yawDeg, double pitchDeg) {
    const render::PixelRect r = meshRect(1.0);
    if (r.width < 16 || r.height < 16)
      return;
    view_ = render::fitView3(first_.renderer.bounds(), style(1.0, meshPanes() - 1), int(r.width),
                             int(r.height), yawDeg, pitchDeg);
    needFit_ = false;
  }

  // Both panes of the split view through the one camera.
  void drawMesh(int pane, double scale, int w, int h) override {
    if (needFit_ && scale == 1.0)
      fit();
    // The perspective depends only on the aspect ratio: the same view at
    // any scale; the text and lines grow with uiScale.
    Pane* p = pane == 0 ? &first_ : beside_ ? &*beside_ : nullptr;
    if (p)
      p->renderer.draw(view_, style(scale, pane, w), w, h);
  }

  // Shift + left press within 8 pixels of an interior vertex takes it, as in
  // 2D: it follows the pointer in the plane through it facing the screen,
  // the worker moving it as far as its tets stay positive and flipping
  // around it; release lets go.
  bool dragsVertex(const glm::dvec2& at) {
    const ImGuiIO& io = ImGui::GetIO();
    const render::PixelRect r = meshRect(1.0);
    const int w = int(r.width), h = int(r.height);
    if (dragged_ >= 0) {
      if (!ImGui::IsMouseDown(0)) {
        dragged_ = -1;
        return true;
      }
      // Mesh units per pixel at the vertex's depth, measured along the
      // screen's x axis; screen y grows downwards.
      const glm::dvec3 p0 = dragFrom_;
      const double eps = 1e-3 * glm::length(first_.renderer.bounds().size());
      const glm::dvec3 a = view_.project(p0, w, h), b = view_.project(p0 + eps * view_.right(), w, h);
      const double perPixel = eps / std::max(glm::length(glm::dvec2(b - a)), 1e-12);
      const glm::dvec2 moved = (toPixel(at) - toPixel(dragPress_)) * perPixel;
      const glm::dvec3 to = p0 + moved.x * view_.right() - moved.y * view_.up();
      if (to != lastDrag_)
        worker_.dragVertex(static_cast<std::uint32_t>(dragged_), to);
      lastDrag_ = to;
      return true;
    }
    if (!io.KeyShift || !ImGui::IsMouseClicked(0) || io.WantCaptureMouse || !cursorInMeshArea() ||
        !snapshot_ || !snapshot_->mesh)
      return false;
    const TetMesh& m = *snapshot_->mesh;
    const glm::dvec2 px = toPixel(at);
    double best = 8.0 * contentScale();
    for (std::size_t v = 0; v < m.points.size(); ++v) {
      if (v < m.boundary.size() && m.boundary[v])
        continue;
      const glm::dvec3 q = view_.project(m.points[v], w, h);
      if (q.z > 0.0 && glm::length(glm::dvec2(q) - px) < best) {
        best = glm::length(glm::dvec2(q) - px);
        dragged_ = static_cast<int>(v);
      }
    }
    if (dragged_ < 0)
      return false;
    dragFrom_ = lastDrag_ = m.points[static_cast<std::size_t>(dragged_)];
    dragStartEnergy_ = snapshot_->energy;
    dragPress_ = at;
    return true;
  }
  bool dragButton(int) const { return true; }
  void drag(int button, const glm::dvec2& moved) {
    if (button == 0)
      view_.orbit(-moved.x * kOrbitDegPerPixel, moved.y * kOrbitDegPerPixel);
    else
      view_.pan(moved * contentScale(), int(meshRect(1.0).height));
  }
  void click(const glm::dvec2& at) { pick(at); }
  void wheel(double turns, const glm::dvec2&) { view_.zoom(std::pow(1.15, turns)); }

  // The mesh view's pixel under a window position: where the renderer drew
  // it (the offscreen target is blitted at meshRect's corner); a position in
  // the split view's second pane is the same place of the first.
  glm::dvec2 toPixel(const glm::dvec2& at) const {
    const render::PixelRect r = meshRect(1.0);
    const double s = contentScale();
    return foldIntoFirstPane({at.x * s - r.x, at.y * s - r.y});
  }

  // A mesh point in window coordinates, where the overlays are drawn;
  // inFront is false for a point behind the eye (the position is then
  // meaningless).
  // In pane `pane` of the split view.
  ImVec2 toScreen(const glm::dvec3& q, bool& inFront, int pane = 0) const {
    const render::PixelRect r = meshRect(1.0);
    const double s = contentScale();
    const glm::dvec3 p = view_.project(q, int(r.width), int(r.height));
    inFront = p.z > 0.0;
    return ImVec2(float((r.x + p.x) / s) + paneOffset(pane), float((r.y + p.y) / s));
  }

  // The tet under a click, for the inspector: the one drawn there, in the
  // half of the split view it falls in, with the slice, filter and shrink as
  // drawn (and the first run's bounds, which the one camera frames); the
  // background clears the selection.
  void pick(const glm::dvec2& at) {
    const render::PixelRect r = meshRect(1.0);
    const int pane = paneAt(at);
    const SnapshotPtr3& shown = paneSnapshot(pane);
    if (r.width < 16 || r.height < 16 || !shown || !shown->mesh)
      return;
    inspectedPane_ = pane;
    const std::vector<double>& values = ui::colourValues3(*shown->values, panels_.view.colourBy);
    panels_.view.selectedTet =
        render::pickTetAtPixel(*shown->mesh, values, style().geometry, first_.renderer.bounds(), view_,
                               toPixel(at), int(r.width), int(r.height));
  }

  // The flips of the state on show in pane `pane` and, while playing, of
  // those before it (flip_marks3.h), on the side of the mesh the slice keeps.
  void drawFlips(int pane) {
    const SnapshotPtr3& shown = paneSnapshot(pane);
    if (!shown || !panels_.view.showFlipped)
      return;
    FlipMarks3& marks = flipMarks_[std::size_t(pane)];
    marks.show(shown);
    const render::TetGeometryOptions geometry = style().geometry;
    const bool slicing = geometry.slice.enabled;
    const glm::dvec3 normal = geometry.slice.normal;
    const double offset = render::sliceOffset(geometry.slice, first_.renderer.bounds());
    ImDrawList* dl = paneDrawList(pane);
    marks.draw(
        dl, status_.playing,
        [this, pane](const glm::dvec3& q) -> std::optional<ImVec2> {
          bool inFront = false;
          const ImVec2 at = toScreen(q, inFront, pane);
          return inFront ? std::optional<ImVec2>(at) : std::nullopt;
        },
        [&](const glm::dvec3& q) { return !slicing || glm::dot(normal, q) <= offset; });
    dl->PopClipRect();
  }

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
    ImDrawList* dl = paneDrawList(0); // the first run's: vertex steps are its alone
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
    if (frontFrom && frontTo)
      drawVertexMove(dl, from, to,
                     vertexMoveLabel(step.vertex, snapshot_->verticesDone, step.moved, step.dragged,
                                     dragEnergyChange()));
    dl->PopClipRect();
  }

  // The inspected tet over the mesh view: its true (unshrunk) edges, its
  // vertices numbered as in the inspector, and the energy gradient at each
  // vertex as an arrow. Drawn over everything, so a typed tet hidden by the
  // slice shows too.
  void drawSelection() {
    const int t = panels_.view.selectedTet;
    const SnapshotPtr3& shown = inspectedSnapshot();
    const int pane = inspectedPane_;
    if (!shown || !shown->mesh || t < 0 || std::size_t(t) >= shown->mesh->tets.size())
      return;
    const TetMesh& m = *shown->mesh;
    const auto& tet = m.tets[std::size_t(t)];
    std::array<glm::dvec3, 4> p;
    std::array<ImVec2, 4> q;
    for (std::size_t i = 0; i < 4; ++i) {
      if (tet[i] >= m.points.size())
        return;
      p[i] = m.points[tet[i]];
      bool inFront = false;
      q[i] = toScreen(p[i], inFront, pane);
      if (!inFront)
        return;
    }
    ImDrawList* dl = paneDrawList(pane);
    const ImU32 outline = IM_COL32(0, 0, 0, 230), edge = IM_COL32(255, 200, 0, 255);
    for (const auto& e : kEdgeVertex)
      dl->AddLine(q[std::size_t(e[0])], q[std::size_t(e[1])], outline, 5.0f);
    for (const auto& e : kEdgeVertex)
      dl->AddLine(q[std::size_t(e[0])], q[std::size_t(e[1])], edge, 2.5f);
    if (panels_.view.showGradients)
      drawGradientArrows(p, q, pane, dl);
    for (std::size_t i = 0; i < 4; ++i) {
      dl->AddCircleFilled(q[i], 4.5f, outline);
      dl->AddCircleFilled(q[i], 3.0f, edge);
      drawLabel(dl, ImVec2(q[i].x + 6.0f, q[i].y - 16.0f), std::string(1, char('0' + i)));
    }
    dl->PopClipRect();
  }

  void drawGradientArrows(const std::array<glm::dvec3, 4>& p, const std::array<ImVec2, 4>& q, int pane,
                          ImDrawList* dl) {
    const TetEnergyGradient g = tetEnergyGradient(p[0], p[1], p[2], p[3]);
    const double scale = gradientArrowScale<glm::dvec3>(p, g.grad);
    if (scale == 0.0)
      return;
    for (std::size_t i = 0; i < 4; ++i) {
      bool inFront = false;
      const ImVec2 tip = toScreen(p[i] + g.grad[i] * scale, inFront, pane);
      if (inFront)
        drawArrow(dl, q[i], tip);
    }
  }

  using ViewerShell::applyOne;
  void applyOne(const ui::SetOptions3& o) { setWorkerOptions(o.options); }
  void applyOne(const ui::ResetView3&) { fitAt(kDefaultYawDeg, kDefaultPitchDeg); }
  void applyOne(const ui::Orbit3& o) { view_.orbit(o.yawDeg, o.pitchDeg); }

  Pane first_;
  std::optional<Pane> beside_; // the split view's second run
  render::View3 view_;
  std::array<FlipMarks3, 2> flipMarks_; // each pane's
  SnapshotPtr3 starOf_;                 // the snapshot whose vertex step star_ holds
  std::vector<std::size_t> star_;       // tets around that step's vertex
};

} // namespace

ViewEnd runView3(GLFWwindow* window, const ViewerOptions& options) {
  return runSession<Viewer3>(window, options);
}

} // namespace vdt
