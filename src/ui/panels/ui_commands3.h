#pragma once
// The 3D panels' commands (ui_commands.h's, with the 3D optimiser's options,
// and the camera's), their keys and the 3D view settings they edit in place.
#include "core/tet/mesh_state3.h"
#include "optim/scheme/optimizer3.h"
#include "ui/panels/ui_commands.h"

#include <vector>

namespace vdt::ui {

using SetOptions3 = SetOptions<Optimizer3Options>;
struct ResetView3 {}; // the default camera angles, fitted to the mesh
struct Orbit3 {       // turn the camera (keyboard)
  double yawDeg = 0.0, pitchDeg = 0.0;
};

using UiCommand3 = UiCommandOf<Optimizer3Options, ResetView3, Orbit3>;
using UiCommands3 = CommandList<UiCommand3>;

// What the tets are coloured by (and what the filter compares); the order
// of the combo box.
enum class ColourBy3 { MinDihedral, EnergyRatio, RadiusRatio };
inline constexpr int kColourBy3Count = 3;
const char* colourByName3(ColourBy3 c); // "min dihedral angle (deg)", ...
// The quantity's natural range: [0, 70.53°] (regular tet) or [0, 1].
double colourByMax3(ColourBy3 c);
// The snapshot's per-tet array of that quantity.
const std::vector<double>& colourValues3(const TetValues3& values, ColourBy3 c);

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
  // Mark the edges flipped by the step shown, the largest energy gains
  // labelled (as ViewSettings2::showFlipped does in 2D).
  bool showFlipped = true;
};

// The 2D keys (Space, N / Right, V, R, S, F) and the 3D view's.
struct KeyMap3 : KeyMap {
  int wireframe = 87; // W
  int slice = 88;     // X
  // With Shift held, the arrows orbit the camera (Right alone steps, as in 2D).
  int left = 263, right = 262, down = 264, up = 265;
  double orbitStepDeg = 5.0;
};

} // namespace vdt::ui
