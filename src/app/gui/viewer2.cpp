#include "app/gui/overlay_marks.h"
#include "app/gui/viewer.h"
#include "app/gui/viewer3.h"
#include "app/gui/viewer_shell.h"

#include <imgui.h>

#include "core/base/atomic_file.h"
#include "core/exact/predicates.h"
#include "core/io/mesh_io2.h"
#include "core/points/scenes.h"
#include "optim/energy/relaxation.h"
#include "optim/energy/triangle_energy.h"
#include "optim/worker/worker2.h"
#include "render/draw/mesh_renderer2.h"
#include "render/view/picture_layout.h"
#include "ui/panels/panels2.h"
#include "ui/widgets/pointer_gesture.h"

#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <optional>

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

// The 2D view: a drag pans, a click picks a triangle, the wheel zooms about
// the cursor.
class Viewer2 : public ViewerShell<Viewer2, OptimizationWorker2, ui::PanelState2, ui::UiCommands2> {
public:
  Viewer2(GLFWwindow* window, const ViewerOptions& options) : ViewerShell(window, options, 2, "triangle") {}

private:
  int dragged_ = -1;         // the vertex under a Shift+drag, or -1
  glm::dvec2 lastDrag_{0.0}; // where it was last sent
  friend ViewerShell;

  static void defaultScene(SceneOptions& scene) {
    if (scene.random == 0) {
      scene.random = 1000;
      scene.domain = "disk-ring";
      scene.seed = 1;
    }
    if (scene.domain.empty())
      scene.domain = "disk";
  }
  static SceneMesh2 loadScene(const SceneOptions& scene) { return loadScene2(scene); }

  void drawPanels() {
    ui::SplitInputs<2> split;
    ui::PanelInputs2 in{snapshot_, status_,    history_,  message_,          messageIsError_,
                        0,         &timeline_, &keyTaps_, splitInputs(split)};
    in.inspectedPane = inspectedPane_;
    ui::drawPanels(in, panels_, commands_);
  }
  void drawOverlays() {
    for (int pane = 0; pane < meshPanes(); ++pane)
      drawFlipGains(pane);
    drawCircumcircle();
    drawGradientArrows();
    drawVertexStep();
  }
  // The split view's second run gets a renderer of its own while it is on.
  void uploadState() {
    if (snapshot_)
      renderer_.update(*snapshot_);
    if (!split_)
      besideRenderer_.reset();
    else if (split_->snapshot) {
      if (!besideRenderer_)
        besideRenderer_.emplace();
      besideRenderer_->update(*split_->snapshot);
    }
  }
  void loaded() {
    renderer_.invalidate();
    if (besideRenderer_)
      besideRenderer_->invalidate();
  }
  void writeMesh(const std::string& path) {
    const Mesh2 shown = meshOfSnapshot(*snapshot_);
    Mesh2 storage;
    writeMesh2(path, inInputUnits(shown, scaleExponent_, storage));
  }
  static int elementCount(const Snapshot2& s) { return int(s.triangles.size()); }
  int& selected() { return panels_.view.selectedTriangle; }
  glm::vec4 backgroundColour() const { return style().background; }
  std::string viewState() const {
    char view[96];
    std::snprintf(view, sizeof view, ", view centre (%.4g, %.4g)", view_.center.x, view_.center.y);
    return view;
  }

  // `width`: the pane's, which the split view's titles are fitted to (0: none).
  render::Style2 style(double scale = 1.0, int pane = 0, int width = 0) const {
    render::Style2 s;
    const ui::ViewSettings2& v = panels_.view;
    s.quantity = static_cast<render::Quantity2>(v.colourBy);
    s.showEdges = v.showEdges;
    s.showFixed = v.showFixed;
    s.showFlipped = v.showFlipped;
    // One colour bar for both halves of the split view (the range is fixed),
    // in the right one; the left keeps its empty column, so the one camera
    // puts both meshes at the same place.
    s.showLegend = v.showLegend && pane == meshPanes() - 1;
    s.highlightTriangle = pane == inspectedPane_ ? v.selectedTriangle : -1; // picked in this half
    s.uiScale = static_cast<float>(contentScale() * scale * options_.uiScale);
    if (width > 0) {
      const render::UiMetrics m = render::uiMetrics2(s);
      s.title = frameTitle(pane, float(width) - 2.0f * m.margin, m.textScale);
    } else {
      s.title = frameTitle(pane);
    }
    return s;
  }

  // The fit needs the mesh view's size: it happens at the next draw.
  void fit() { needFit_ = true; }
  // Both panes of the split view through the one camera.
  void drawMesh(int pane, double scale, int w, int h) override {
    if (needFit_ && scale == 1.0) {
      view_ = render::fitView2(renderer_.bounds(), style(1.0, meshPanes() - 1), w, h);
      needFit_ = false;
    }
    render::MeshRenderer2* renderer = pane == 0 ? &renderer_ : besideRenderer_ ? &*besideRenderer_ : nullptr;
    if (renderer)
      renderer->draw(scale == 1.0 ? view_ : view_.scaled(scale), style(scale, pane, w), w, h);
  }

  // A window position in the mesh view's pixels (of the first pane: a
  // position in the second is the same place of the mesh).
  glm::dvec2 cursorPixel(const glm::dvec2& at) const {
    const ui::PanelRect& area = panels_.layout.mesh;
    return foldIntoFirstPane((at - glm::dvec2(area.min.x, area.min.y)) * contentScale());
  }
  bool dragButton(int button) const { return button == 0; }
  // Shift + left press within 8 pixels of an interior vertex takes it: while
  // the button is down the worker moves it to the pointer (re-Delaunayed as
  // it goes, its flips lit, the energy updated); release lets go, and the
  // optimiser goes on from there when played.
  bool dragsVertex(const glm::dvec2& at) {
    const ImGuiIO& io = ImGui::GetIO();
    const render::PixelRect r = meshRect(1.0);
    const glm::dvec2 p = view_.pixelToMesh(cursorPixel(at), int(r.width), int(r.height));
    if (dragged_ >= 0) {
      if (!ImGui::IsMouseDown(0)) {
        dragged_ = -1;
        return true;
      }
      if (p != lastDrag_)
        worker_.dragVertex(static_cast<std::uint32_t>(dragged_), p);
      lastDrag_ = p;
      return true;
    }
    if (!io.KeyShift || !ImGui::IsMouseClicked(0) || io.WantCaptureMouse || !cursorInMeshArea())
      return false;
    const Snapshot2& s = *snapshot_;
    const double reach = 8.0 * contentScale() / view_.pixelsPerUnit;
    double best = reach;
    for (std::size_t v = 0; v < s.positions.size(); ++v)
      if (!s.fixed[v] && glm::length(s.positions[v] - p) < best) {
        best = glm::length(s.positions[v] - p);
        dragged_ = static_cast<int>(v);
      }
    lastDrag_ = p;
    dragStartEnergy_ = s.energy;
    return dragged_ >= 0;
  }
  void drag(int, const glm::dvec2& moved) { view_.panPixels(moved * contentScale()); }
  // A click picks in the half it falls in: that run's triangle there.
  void click(const glm::dvec2& at) {
    const render::PixelRect r = meshRect(1.0);
    const int pane = paneAt(at);
    if (!paneSnapshot(pane))
      return;
    inspectedPane_ = pane;
    pick(*paneSnapshot(pane), view_.pixelToMesh(cursorPixel(at), int(r.width), int(r.height)));
  }
  void wheel(double turns, const glm::dvec2& at) {
    const render::PixelRect r = meshRect(1.0);
    view_.zoomAbout(cursorPixel(at), std::pow(1.15, turns), int(r.width), int(r.height));
  }

  // A mesh point in window coordinates, where the overlays are drawn, in
  // pane `pane` of the split view.
  ImVec2 toScreen(const glm::dvec2& q, int pane = 0) const {
    const render::PixelRect r = meshRect(1.0);
    const ui::PanelRect& area = panels_.layout.mesh;
    const double s = contentScale();
    const glm::dvec2 px = view_.meshToPixel(q, int(r.width), int(r.height));
    return ImVec2(float(area.min.x + px.x / s) + paneOffset(pane), float(area.min.y + px.y / s));
  }

  // The triangle of `s` under a mesh point, for the inspector.
  void pick(const Snapshot2& s, const glm::dvec2& p) {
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

  // The inspected triangle's circumcircle, with the vertices strictly inside
  // it (exact incircle) marked: none while the mesh is Delaunay.
  void drawCircumcircle() {
    const int t = panels_.view.selectedTriangle;
    const SnapshotPtr2& shown = inspectedSnapshot();
    if (!shown || !panels_.view.showCircumcircle || t < 0 || std::size_t(t) >= shown->triangles.size())
      return;
    const int pane = inspectedPane_;
    const auto& tri = shown->triangles[std::size_t(t)];
    const glm::dvec2 a = shown->positions[tri[0]], b = shown->positions[tri[1]], c = shown->positions[tri[2]];
    const glm::dvec2 o = circumcentre(a, b, c);
    const float radius = float(glm::length(a - o) * view_.pixelsPerUnit / contentScale());
    ImDrawList* dl = paneDrawList(pane);
    dl->AddCircle(toScreen(o, pane), radius, IM_COL32(230, 60, 140, 255), 96, 2.0f);
    for (const glm::dvec2& p : shown->positions)
      if (predicates::incircle(a, b, c, p) > 0)
        dl->AddCircleFilled(toScreen(p, pane), 5.0f, IM_COL32(230, 40, 40, 255));
    dl->PopClipRect();
  }

  // The energy gradient at the inspected triangle's vertices.
  void drawGradientArrows() {
    const int t = panels_.view.selectedTriangle;
    const SnapshotPtr2& shown = inspectedSnapshot();
    if (!shown || !panels_.view.showGradients || t < 0 || std::size_t(t) >= shown->triangles.size())
      return;
    const int pane = inspectedPane_;
    const auto& tri = shown->triangles[std::size_t(t)];
    std::array<glm::dvec2, 3> p;
    for (std::size_t k = 0; k < 3; ++k)
      p[k] = shown->positions[tri[k]];
    const TriangleEnergyGradient g = triangleEnergyGradient(p[0], p[1], p[2]);
    const double scale = gradientArrowScale<glm::dvec2>(p, g.grad);
    if (scale == 0.0)
      return;
    ImDrawList* dl = paneDrawList(pane);
    for (std::size_t k = 0; k < 3; ++k)
      drawArrow(dl, toScreen(p[k], pane), toScreen(p[k] + g.grad[k] * scale, pane));
    dl->PopClipRect();
  }

  // The flips of the states shown lately in pane `pane` (each run of the
  // split view its own): those of the state on show, the largest gains
  // labelled (overlay_marks.h), and, while playing, those
  // of the three states before it fading out, so a run shows where the
  // repair has been working.
  struct ShownFlip {
    glm::dvec2 a, b;
    float gain;
  };
  struct PaneFlips {
    SnapshotPtr2 of; // the snapshot marks.current() is of
    RecentMarks<ShownFlip> marks;
  };
  void drawFlipGains(int pane) {
    const SnapshotPtr2& shown = paneSnapshot(pane);
    PaneFlips& flips = flips_[std::size_t(pane)];
    if (!shown || !panels_.view.showFlipped)
      return;
    if (shown != flips.of) {
      std::vector<ShownFlip>& current = flips.marks.next(flips.of && shown->iteration > flips.of->iteration);
      for (std::size_t i = 0; i < shown->flippedEdges.size(); ++i) {
        const auto& e = shown->flippedEdges[i];
        current.push_back({shown->positions[e[0]], shown->positions[e[1]],
                           i < shown->flipGain.size() ? shown->flipGain[i] : NAN});
      }
      flips.of = shown;
    }
    ImDrawList* dl = paneDrawList(pane);
    // Only while playing: which earlier states a frame saw depends on the
    // machine's speed, and a paused picture (--until-iteration K) must be
    // the same every time.
    const std::size_t fading = status_.playing ? flips.marks.recent().size() : 0;
    for (std::size_t age = 0; age < fading; ++age) {
      for (const ShownFlip& f : flips.marks.recent()[age])
        dl->AddLine(toScreen(f.a, pane), toScreen(f.b, pane), fadedFlipColour(age), 2.0f);
    }
    std::vector<GainLabel> labels;
    for (const ShownFlip& f : flips.marks.current())
      if (!std::isnan(f.gain))
        labels.push_back({toScreen(0.5 * (f.a + f.b), pane), f.gain});
    drawGainLabels(dl, std::move(labels), kFlipLabels);
    dl->PopClipRect();
  }
  static constexpr std::size_t kFlipLabels = 24; // more would cover the mesh
  std::array<PaneFlips, 2> flips_;

  // A thesis vertex step: where the vertex was, where it went.
  void drawVertexStep() {
    if (!snapshot_ || snapshot_->vertexStep.vertex == VertexStep2::kNone)
      return;
    const VertexStep2& step = snapshot_->vertexStep;
    drawVertexMove(
        ImGui::GetBackgroundDrawList(), toScreen(step.from), toScreen(step.to),
        vertexMoveLabel(step.vertex, snapshot_->verticesDone, step.moved, step.dragged, dragEnergyChange()));
  }

  using ViewerShell::applyOne;
  void applyOne(const ui::SetOptions2& o) { setWorkerOptions(o.options); }

  render::MeshRenderer2 renderer_;
  std::optional<render::MeshRenderer2> besideRenderer_; // the split view's second run
  render::View2 view_;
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
      o.energy = end.energy;
      o.split = end.split;
      o.play = false;
      if (o.frames > 0)
        o.frames = std::max(1, o.frames - end.frames);
    }
  });
}

} // namespace vdt
