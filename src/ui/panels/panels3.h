#pragma once
// The 3D panel set (panels.h): its types, and the view controls (colour,
// wireframe, slice, shrink, filter, camera) it shows under their own
// header. Inside the shared frame it draws the statistics of
// panel_statistics3.h, the tet inspector of panel_inspector3.h and the plot
// columns of panel_plots3.h (energy, minimum dihedral angle, dihedral
// histogram); with Shift held the arrows orbit the camera.
#include "optim/scheme/optimizer3.h"
#include "optim/worker/snapshot3.h"
#include "ui/panels/panel_plots3.h"
#include "ui/panels/panels.h"
#include "ui/panels/ui_commands3.h"
#include "ui/widgets/panel_common.h"

namespace vdt::ui {

// Where the 3D view controls were drawn.
struct ViewPanelState3 {
  ItemRect sliceRect, sliceSliderRect, shrinkSliderRect, filterRect, thresholdSliderRect, wireframeRect,
      fitRect, resetViewRect;
};

template <>
struct PanelTypes<3> : PanelTypesOf<Snapshot3, Optimizer3Options, UiCommand3, ViewSettings3, ViewPanelState3,
                                    KeyMap3, PlotsState3> {};
using PanelInputs3 = PanelInputs<3>;
using PanelState3 = PanelState<3>;

// The 3D view controls, into the current window.
void drawViewPanel3(ViewSettings3& view, ViewPanelState3& rects, UiCommands3& out);

} // namespace vdt::ui
