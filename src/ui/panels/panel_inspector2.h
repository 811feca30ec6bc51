#pragma once
// The selected triangle: its vertices, angles, Λ terms, energy and the
// energy gradient at each vertex (the app draws those as arrows), in the
// inspector frame of panel_inspector.h.
#include "optim/worker/snapshot2.h"
#include "ui/panels/ui_commands2.h"
#include "ui/widgets/panel_common.h"

namespace vdt::ui {

// Draws into the current window. Edits view.selectedTriangle (typed index;
// kept within [-1, triangles - 1]) and view.showGradients; fieldRect, when
// given, receives the index field's rectangle. `s` may be null. Returns
// whether a triangle was shown.
bool drawInspectorPanel2(const Snapshot2* s, ViewSettings2& view, ItemRect* fieldRect = nullptr);

} // namespace vdt::ui
