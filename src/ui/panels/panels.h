#pragma once
// All panels in their default arrangement, and the keyboard shortcuts: one
// panel set for both dimensions. Controls (optimiser, scene and view,
// export) on the left, statistics and the inspector on the right, three plots
// along the bottom, the mesh in what is left (panel_layout.h). A dimension
// gives its types as PanelTypes<Dim> (panels2.h, panels3.h) and what it
// draws inside the shared frame as PanelParts<Dim> (panels2.cpp,
// panels3.cpp).
//
// Each frame, between ImGui::NewFrame() and ImGui::Render(), the app calls
//   ui::PanelInputs2 in{worker.latest(), worker.status(), history, message, isError};
//   ui::UiCommands2 commands;
//   ui::drawPanels(in, panelState, commands); // panelState: a ui::PanelState2
// (the 3D view the same with PanelInputs3, UiCommands3 and PanelState3) and
// then applies commands.list in order and reads panelState.view.
#include "optim/scheme/run_history.h"
#include "optim/worker/optimization_worker.h"
#include "ui/panels/panel_export.h"
#include "ui/panels/panel_optimiser.h"
#include "ui/panels/panel_scene.h"
#include "ui/panels/panel_statistics.h"
#include "ui/panels/ui_commands.h"
#include "ui/widgets/key_taps.h"
#include "ui/widgets/panel_common.h"
#include "ui/widgets/panel_layout.h"

#include <cstddef>
#include <memory>
#include <span>
#include <string>

namespace vdt::ui {

// A dimension's types: panels2.h and panels3.h specialise PanelTypes<Dim>
// as a PanelTypesOf.
template <int Dim> struct PanelTypes;

template <class SnapshotType, class OptionsType, class CommandType, class ViewType, class ViewRectsType,
          class KeysType, class PlotsType>
struct PanelTypesOf {
  using Snapshot = SnapshotType;   // what the worker publishes
  using Options = OptionsType;     // the optimiser's options
  using Command = CommandType;     // a UiCommandOf<Options, the view's commands...>
  using View = ViewType;           // the view settings the app reads every frame
  using ViewRects = ViewRectsType; // where the view controls were drawn
  using Keys = KeysType;           // a KeyMap, with the view's keys
  using Plots = PlotsType;         // the plot columns' settings (and what they remember)
};

template <int Dim> using UiCommands = CommandList<typename PanelTypes<Dim>::Command>;

// The split view's second run, beside the first (PanelInputs::split): its
// newest snapshot, status and history, and both runs' energies, which name
// the plots' series.
template <int Dim> struct SplitInputs {
  std::shared_ptr<const typename PanelTypes<Dim>::Snapshot> snapshot; // null until its scene is ready
  WorkerStatus status;
  std::span<const HistoryRow> history;
  Energy first = Energy::Hyperbolic; // the left half's
  Energy energy = Energy::Odt;       // this run's, the right half's
  std::size_t shownElements = 0;     // as PanelInputs' (3D), of this run's view
};

template <int Dim> struct PanelInputs {
  std::shared_ptr<const typename PanelTypes<Dim>::Snapshot>
      snapshot;                        // the newest one; null before the first scene
  WorkerStatus status;                 // taken in the same frame
  std::span<const HistoryRow> history; // the worker's history, iteration 1 first
  // The app's reply to the last command (file written, load failed, ...).
  std::string message;
  bool messageIsError = false;
  // The elements the view shows after its cuts (3D: the tets left by slice
  // and filter, from the renderer); the 2D view shows them all and leaves it 0.
  std::size_t shownElements = 0;
  // The worker's timeline (null: none drawn).
  const TimelineInfo* timeline = nullptr;
  // The window's key taps: presses queued within one frame (null: none).
  KeyTaps* taps = nullptr;
  // The split view's second run (null: no split view).
  const SplitInputs<Dim>* split = nullptr;
  // The run whose element the inspector shows: 0 the first, 1 the split
  // view's second (the element was picked in its half).
  int inspectedPane = 0;
};

template <int Dim> struct PanelState {
  // With the dimension's defaults: its first domain, its mesh format.
  PanelState();

  OptimiserPanelState<typename PanelTypes<Dim>::Options> optimiser;
  ScenePanelState scene;
  ExportPanelState exporting;
  typename PanelTypes<Dim>::View view; // read by the app every frame
  typename PanelTypes<Dim>::ViewRects viewRects;
  typename PanelTypes<Dim>::Keys keys;
  typename PanelTypes<Dim>::Plots plots;
  ItemRect inspectorFieldRect; // the inspector's element index field

  // Output: the layout of the last frame (the panels move back to it when
  // the window's size changes).
  PanelLayout layout;
  LayoutKey layoutMadeFor;
  // Lecture mode: Tab hides the panels and the mesh takes the window (the
  // shortcuts still work).
  bool panelsHidden = false;
};

// PanelState's constructor, drawPanels and handleShortcuts are defined in
// panels_impl.h and instantiated by panels2.cpp and panels3.cpp.
template <int Dim> void drawPanels(const PanelInputs<Dim>& in, PanelState<Dim>& state, UiCommands<Dim>& out);

// The shortcuts of state.keys, unless ImGui wants the keyboard (a text field
// is active): the run keys, screenshot and fit view, and the view's own.
// drawPanels calls it; separate for apps with their own layout.
template <int Dim>
void handleShortcuts(const PanelInputs<Dim>& in, PanelState<Dim>& state, UiCommands<Dim>& out);

// The words that differ between the dimensions' panel sets.
struct PanelTexts {
  const char* thesisTooltip;       // the thesis scheme's line in the scheme's tooltip
  ImGuiTreeNodeFlags exportHeader; // DefaultOpen: the Export header starts open
  const char* meshPath;            // the mesh export's default path
  const char* meshExtensions;      // the formats it writes
  const char* historyFormat;       // the history export's tooltip (null: none)
  const char* viewKeys;            // the keys hint after the run keys': the view's keys and mouse
};

// What a dimension shows inside the shared frame. Declared here once; each
// dimension defines the members for its Dim in panels2.cpp or panels3.cpp,
// where drawPanels<Dim> is instantiated (panels_impl.h), and nothing else
// uses them.
template <int Dim> struct PanelParts {
  using Types = PanelTypes<Dim>;
  static const PanelTexts texts;
  static const SceneChoices sceneChoices;
  // Once a frame, before anything is drawn.
  static void beginFrame(const PanelInputs<Dim>& in, PanelState<Dim>& state);
  // The lines under the optimiser's controls.
  static void drawRunStatus(const WorkerStatus& status);
  // The scene panel and the view controls, with their headers.
  static void drawSceneAndView(PanelState<Dim>& state, UiCommands<Dim>& out);
  // The statistics rows of the first run's snapshot, or (beside) of the
  // split view's second run's; the snapshot is there.
  static StatisticsRows statisticsRows(const PanelInputs<Dim>& in, const PanelState<Dim>& state, bool beside);
  // The inspector of the snapshot's selected element; true when one was shown.
  static bool drawInspector(const typename Types::Snapshot* s, typename Types::View& view,
                            ItemRect* fieldRect);
  // The plots' columns 0, 1 and 2.
  static void drawPlot(int column, const PanelInputs<Dim>& in, PanelState<Dim>& state);
  // The view's keys; true when they take the keyboard this frame (the run
  // keys then do not apply).
  static bool viewShortcuts(PanelState<Dim>& state, UiCommands<Dim>& out);
};

} // namespace vdt::ui
