#pragma once
// The 2D panels' commands (ui_commands.h's, with the 2D optimiser's
// options) and the 2D view settings they edit in place.
#include "optim/scheme/optimizer2.h"
#include "ui/panels/ui_commands.h"

namespace vdt::ui {

using SetOptions2 = SetOptions<Optimizer2Options>;
using UiCommand2 = UiCommandOf<Optimizer2Options>;
using UiCommands2 = CommandList<UiCommand2>;

// The order of render::Quantity2, so the app can convert with a static_cast
// (ui may not include render).
enum class ColourBy2 { EnergyRatio, MinAngle, RadiusRatio };

// Read by the app every frame; the panels change it in place.
struct ViewSettings2 {
  ColourBy2 colourBy = ColourBy2::EnergyRatio;
  bool showEdges = true;
  bool showFixed = true;   // dots on the fixed (boundary) vertices
  bool showFlipped = true; // highlight the edges flipped in the last iteration
  bool showLegend = true;
  bool showGradients = true; // arrows at the inspected triangle's vertices
  // The inspected triangle's circumcircle, and any vertex strictly inside it
  // (none in a Delaunay mesh: the empty-circle property made visible).
  bool showCircumcircle = true;
  // The inspected triangle: set by the app's picking or typed in the
  // inspector; -1 for none.
  int selectedTriangle = -1;
};

} // namespace vdt::ui
