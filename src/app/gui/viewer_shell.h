#pragma once
// The viewer shell: what the 2D and the 3D view (viewer2.cpp, viewer3.cpp) do
// the same way around their own renderer, camera and panels. It loads the
// scene (the dimension's default when none is given) and hands a scene of
// the other dimension to the other view; draws the panels and applies their
// commands; tells clicks from drags on the mesh and routes them; clears an
// inspected element that a new state no longer has; exports the mesh; and
// ends a scripted run's line with what the view shows.
//
// The view (Derived) gives its dimension and the name of its element
// ("triangle", "tet") to the constructor and supplies, besides
// WindowSession's drawMesh (pane 1: the split view's second run, with
// WorkerSession's paneSnapshot and frameTitle of the pane):
//   static void defaultScene(SceneOptions&)    the scene when none is given
//   static auto loadScene(const SceneOptions&) the dimension's SceneMesh
//   bool dragsVertex(glm::dvec2 at)            a vertex drag under way or begun here
//   void drawPanels()                          the panels of this frame (into panels_, commands_)
//   void drawOverlays()                        marks over the mesh (selection, arrows, vertex step)
//   void uploadState()                         hands the renderer this frame's snapshot
//   void writeMesh(const std::string& path)    the shown state as a mesh file, in
//                                              the input's units (scaleExponent_)
//   static int elementCount(const Snapshot&)   elements in a state
//   int& selected()                            the inspected element (-1: none) of
//                                              inspectedSnapshot()
//   bool dragButton(int button)                buttons that drag the view
//   void drag(int button, glm::dvec2 moved)    a drag step (window coordinates)
//   void click(glm::dvec2 at)                  a click on the mesh (window coordinates)
//   void wheel(double turns, glm::dvec2 at)    the wheel over the mesh
//   void fit()                                 frames the mesh (FitView, a new scene)
//   std::string viewState() const              ", camera yaw 30.0 pitch 20.0"
//   glm::vec4 backgroundColour() const
//   void loaded()                              after a new scene went to the worker
#include "app/cli/scene_input.h"
#include "app/gui/worker_session.h"
#include "ui/widgets/pointer_gesture.h"

#include <cmath>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>
#include <imgui.h>
#include <string>
#include <utility>

namespace vdt {

template <class Derived, class Worker, class PanelState, class Commands>
class ViewerShell : public WorkerSession<Worker> {
public:
  ViewerShell(GLFWwindow* window, const ViewerOptions& options, int dimension, const char* element)
      : WorkerSession<Worker>(window, options), dimension_(dimension), element_(element) {
    panels_.optimiser.options = this->worker_.options();
  }

  void loadInitialScene() {
    SceneOptions scene = this->options_.scene;
    if (scene.in.empty()) {
      Derived::defaultScene(scene);
      panels_.scene.spec = {scene.domain, scene.random, scene.seed};
    }
    load(Derived::loadScene(scene));
    panels_.optimiser.perFrame = this->options_.perFrame;
    if (!this->options_.split.empty())
      applyOne(ui::SetSplit{true, parseEnergy(this->options_.split)});
    if (this->options_.untilIteration > 0)
      applyOne(ui::Step{this->options_.untilIteration}); // both runs of a split view
    else if (this->options_.play)
      applyOne(ui::Play{this->options_.perFrame});
  }

protected:
  using Base = WorkerSession<Worker>;
  using Base::applyOne;

  void update() override {
    this->fetchWorkerState();
    // A new scene (or a rebuilt one with fewer elements) may not have the
    // inspected index any more.
    int& selected = self().selected();
    const auto& inspected = inspectedSnapshot();
    if (inspected && selected >= Derived::elementCount(*inspected))
      selected = -1;
    self().uploadState();
  }

  void buildUi() override {
    commands_.clear();
    self().drawPanels();
    handleMouse();
    self().uploadState(); // the panels may have changed what is coloured by
    self().drawOverlays();
  }

  void applyCommands() override {
    this->applyEach(commands_, [&](const auto& command) { self().applyOne(command); });
  }

  bool idle() const override { return Base::idle() && !gesture_.active(); }
  const ui::PanelRect& meshArea() const override { return panels_.layout.mesh; }
  glm::vec4 background() const override { return self().backgroundColour(); }
  // For a scripted run's last line: the view and the inspected element too.
  std::string shownState() const override {
    std::string s = Base::shownState() + self().viewState();
    const int selected = const_cast<Derived&>(self()).selected();
    if (selected >= 0)
      s += std::string(", ") + element_ + " " + std::to_string(selected) + " inspected" +
           (inspectedPane_ == 1 ? " in the right half" : "");
    return s;
  }

  // A press on the mesh becomes a click (it picks) or a drag (it moves the
  // view by the whole way from the press, also over the panels, and never
  // picks): ui/widgets/pointer_gesture.h tells them apart. The wheel zooms.
  void handleMouse() {
    const ImGuiIO& io = ImGui::GetIO();
    const double turns = this->takeScroll();
    if (!this->snapshot_) {
      gesture_.cancel();
      return;
    }
    const glm::dvec2 at(double(io.MousePos.x), double(io.MousePos.y));
    if (self().dragsVertex(at)) // Shift+drag on a vertex (2D)
      return;
    if (gesture_.active()) {
      const int button = gesture_.button();
      const ui::PointerGesture::Step step = gesture_.update(at, ImGui::IsMouseDown(button));
      self().drag(button, step.drag);
      if (step.click && button == 0)
        self().click(at);
      return;
    }
    if (io.WantCaptureMouse || !this->cursorInMeshArea())
      return;
    if (turns != 0.0)
      self().wheel(turns, at);
    for (int button : {0, 1, 2})
      if (self().dragButton(button) && ImGui::IsMouseClicked(button)) {
        gesture_.press(button, at);
        break;
      }
  }

  void applyOne(const ui::StepVertex&) { this->worker_.stepVertex(); }
  void applyOne(const ui::FitView&) { self().fit(); }
  void applyOne(const ui::Regenerate& r) {
    SceneOptions scene;
    scene.random = r.spec.n;
    scene.domain = r.spec.domain;
    scene.seed = r.spec.seed;
    open(scene);
  }
  void applyOne(const ui::LoadFile& f) {
    SceneOptions scene;
    scene.in = f.path;
    open(scene);
  }
  void applyOne(const ui::Screenshot& s) { this->saveScreenshot(s); }
  // The split view on (with the energy of the run beside) or off; the
  // panes' size changed, so the view is framed again.
  void applyOne(const ui::SetSplit& s) {
    if (s.on) {
      this->startSplit(s.energy);
    } else {
      this->stopSplit();
      if (inspectedPane_ == 1)
        self().selected() = -1; // its run is gone
      inspectedPane_ = 0;
    }
    panels_.optimiser.split = s.on;
    panels_.optimiser.splitEnergy = s.energy;
    needFit_ = true;
  }
  void applyOne(const ui::ExportMesh& e) {
    if (!this->snapshot_)
      return;
    self().writeMesh(e.path);
    this->saySaved("mesh of iteration " + std::to_string(this->snapshot_->iteration), e.path);
  }

  // A scene of this view's dimension is loaded here; one of the other opens
  // the other view in this window.
  void open(SceneOptions scene) {
    if (sceneDimension(scene) != dimension_)
      return this->switchTo(scene);
    load(Derived::loadScene(scene));
  }

  template <class SceneMesh> void load(SceneMesh scene) {
    this->stopPacing();
    this->loadWorkers(std::move(scene.mesh));
    this->scaleExponent_ = scene.scaleExponent;
    self().selected() = -1;
    inspectedPane_ = 0;
    self().loaded();
    needFit_ = true;
    panels_.scene.current = scene.description;
    panels_.scene.domain = scene.domain;
    this->announceLoaded(scene.description, scene.duplicates);
  }

  // The pane whose run's element the inspector shows: the one it was
  // picked in (1: the split view's right half).
  const auto& inspectedSnapshot() const { return this->paneSnapshot(inspectedPane_); }

  PanelState panels_;
  Commands commands_; // of the frame drawn last
  int inspectedPane_ = 0;
  double dragStartEnergy_ = 0.0; // the energy when the last vertex drag began
  // What the drag shown has cost since its press, for its label; none (NaN)
  // for a past state of the timeline, whose press is not the last one.
  double dragEnergyChange() const {
    return this->status_.viewingPast ? std::nan("") : this->snapshot_->energy - dragStartEnergy_;
  }
  ui::PointerGesture gesture_; // the press on the mesh in progress, window coordinates
  bool needFit_ = true;        // frame the mesh at the next draw

private:
  const int dimension_;
  const char* const element_;

  Derived& self() { return static_cast<Derived&>(*this); }
  const Derived& self() const { return static_cast<const Derived&>(*this); }
};

} // namespace vdt
