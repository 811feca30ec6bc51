#pragma once
// The panels of the 3D visualiser, in the 2D arrangement (panels2.h's
// defaultLayout): optimiser, scene, view and export controls on the left,
// statistics and the tet inspector on the right, the energy, minimum-dihedral and dihedral-angle
// plots along the bottom, the mesh in what is left. Like the 2D panels they
// read a snapshot and the worker's status and hand back commands; no GL.
//
// Each frame, between ImGui::NewFrame() and ImGui::Render(), the app calls
//   PanelInputs3 in{worker.latest(), worker.status(), history, message, isError};
//   ui::UiCommands3 commands;
//   ui::drawPanels3(in, panelState, commands);
// then applies commands.list in order and reads panelState.view.
#include "core/points/scenes.h"
#include "optim/worker/snapshot3.h"
#include "optim/worker/worker3.h"
#include "ui/panels/panels2.h"
#include "ui/panels/ui_commands.h"
#include "ui/widgets/panel_common.h"
#include "ui/widgets/plot_widget.h"

#include <span>
#include <string>
#include <variant>
#include <vector>

namespace vdt::ui {

// --- Commands ---------------------------------------------------------------
// Play, Pause, Step, Reset, Regenerate, LoadFile, Screenshot, ExportMesh,
// ExportHistory and FitView are the 2D ones (ui_commands.h).
struct SetOptions3 {
  Optimizer3Options options;
};
struct ResetView3 {}; // the default camera angles, fitted to the mesh
struct Orbit3 {       // turn the camera (keyboard)
  double yawDeg = 0.0, pitchDeg = 0.0;
};

using UiCommand3 = std::variant<Play, Pause, SetPace, Step, StepVertex, Reset, SetOptions3, Regenerate,
                                LoadFile, Screenshot, ExportMesh, ExportHistory, FitView, ResetView3, Orbit3>;

using UiCommands3 = CommandList<UiCommand3>;

// --- State ------------------------------------------------------------------

// What the tets are coloured by (and what the filter compares); the order
// of the combo box.
enum class ColourBy3 { MinDihedral, EnergyRatio, RadiusRatio };
inline constexpr int kColourBy3Count = 3;
const char* colourByName(ColourBy3 c); // "min dihedral angle (deg)", ...
// The quantity's natural range: [0, 70.53°] (regular tet) or [0, 1].
double colourByMax(ColourBy3 c);
// The snapshot's per-tet array of that quantity.
const std::vector<double>& colourValues(const TetValues3& values, ColourBy3 c);

// Read by the app every frame; the panels change it in place.
struct ViewSettings3 {
  ColourBy3 colourBy = ColourBy3::MinDihedral;
  bool wireframe = true; // the tets' edges over their faces
  bool showLegend = true;
  bool slice = true;          // cut away the tets beyond a plane
  int sliceAxis = 0;          // 0 x, 1 y, 2 z
  float slicePosition = 0.5f; // 0: at the mesh's low end (nothing left), 1: at its high end (all)
  float shrink = 0.9f;        // 1: tets at full size
  // Show only the tets worse (smaller) than the threshold, in the units of
  // the quantity coloured by; one threshold per quantity.
  bool filter = false;
  float filterThreshold[kColourBy3Count] = {20.0f, 0.5f, 0.5f};
  float threshold() const { return filterThreshold[int(colourBy)]; }
  // The inspected tet (an index into the snapshot's tets; -1: none), picked
  // by a click on the view or typed in the inspector.
  int selectedTet = -1;
  bool showGradients = true; // arrows at the inspected tet's vertices
};

// 3D shortcuts on top of the 2D ones (KeyMap: Space, N / Right, R, S, F).
struct KeyMap3 {
  KeyMap common;
  int wireframe = 87; // W
  int slice = 88;     // X
  // With Shift held, the arrows orbit the camera (Right alone steps, as in 2D).
  int left = 263, right = 262, down = 264, up = 265;
  double orbitStepDeg = 5.0;
};

struct OptimiserPanelState3 {
  // The UI's copy of the options: the app sets it once (to what it gave the
  // worker); every change here is sent as SetOptions3 (sliders on release).
  Optimizer3Options options;
  int stepCount = 1;
  int perFrame = 0; // iterations per frame while playing; 0: as fast as possible
  ItemRect playPauseRect, stepRect, resetRect, schemeRect, stepSliderRect, tolRect, perFrameRect,
      stepVertexRect;
};

struct ScenePanelState3 {
  SceneSpec spec{"cube", 1000, 1};
  std::string path;
  ItemRect regenerateRect, pathRect, loadRect, otherDimensionRect;
};

struct ViewPanelState3 {
  ItemRect sliceRect, sliceSliderRect, shrinkSliderRect, filterRect, thresholdSliderRect, wireframeRect,
      fitRect, resetViewRect;
};

struct PlotsState3 {
  bool logDeficit = false;
  bool sliverFraction = false; // plot the share of tets with min dihedral < 10° instead of the minimum
  int binDeg = 1;              // dihedral histogram bin width: 1, 2, 3, 5 or 10 degrees
  bool showInitial = true;
};

// The 2D export panel's state, with a 3D mesh format.
inline ExportPanelState exportPanelState3() {
  ExportPanelState s;
  s.meshPath = "vdt_mesh.mesh";
  return s;
}

struct PanelState3 {
  OptimiserPanelState3 optimiser;
  ScenePanelState3 scene;
  ViewSettings3 view;
  ViewPanelState3 viewRects;
  ExportPanelState exporting = exportPanelState3();
  PlotsState3 plots;
  ItemRect inspectorFieldRect; // the inspector's tet index field
  KeyMap3 keys;
  // Output: the layout of the last frame.
  PanelLayout layout;
  ImVec2 layoutDisplaySize{0.0f, 0.0f};
};

struct PanelInputs3 {
  SnapshotPtr3 snapshot;               // the newest one; null before the first scene
  WorkerStatus status;                 // taken in the same frame
  std::span<const HistoryRow> history; // iteration 1 first
  std::string message;                 // the app's reply to the last command
  bool messageIsError = false;
  std::size_t shownTets = 0; // tets the view shows after slice and filter (from the renderer)
};

void drawPanels3(const PanelInputs3& in, PanelState3& state, UiCommands3& out);
void handleShortcuts3(const PanelInputs3& in, PanelState3& state, UiCommands3& out);

// --- Pieces, for tests --------------------------------------------------------

// Energy (or E_best − E) against iteration: iteration 0 from the status,
// then one point per history row.
void energySeries3(const WorkerStatus& status, std::span<const HistoryRow> history, bool deficit,
                   std::vector<double>& x, std::vector<double>& y);
// The minimum dihedral angle (or, with `sliverFraction`, the percentage of
// tets whose minimum dihedral angle is below 10°) against iteration.
void minDihedralSeries3(const WorkerStatus& status, std::span<const HistoryRow> history, bool sliverFraction,
                        std::vector<double>& x, std::vector<double>& y);
// 1° bins summed `factor` at a time (the last bin takes what is left).
std::vector<std::size_t> mergeBins(std::span<const std::size_t> bins, int factor);

} // namespace vdt::ui
