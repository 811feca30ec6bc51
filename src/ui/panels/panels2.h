#pragma once
// The 2D panel set (panels.h): its types, and the view controls it shows
// under the scene. Inside the shared frame it draws the statistics of
// panel_statistics2.h, the triangle inspector of panel_inspector2.h and the
// plot columns of panel_plots2.h (energy and minimum angle, angle and cross
// ratio histograms).
#include "optim/scheme/optimizer2.h"
#include "optim/worker/snapshot2.h"
#include "ui/panels/panel_plots2.h"
#include "ui/panels/panels.h"
#include "ui/panels/ui_commands2.h"
#include "ui/widgets/panel_common.h"

namespace vdt::ui {

// Where the 2D view controls were drawn.
struct ViewPanelState2 {
  ItemRect fitRect;
};

template <>
struct PanelTypes<2> : PanelTypesOf<Snapshot2, Optimizer2Options, UiCommand2, ViewSettings2, ViewPanelState2,
                                    KeyMap, PlotsState2> {};
using PanelInputs2 = PanelInputs<2>;
using PanelState2 = PanelState<2>;

// The 2D view controls (colour, edges, fixed vertices, flipped edges,
// legend, Fit view), fields `labelW` short of the window's width.
void drawViewPanel2(ViewSettings2& view, ViewPanelState2& rects, float labelW, UiCommands2& out);

} // namespace vdt::ui
