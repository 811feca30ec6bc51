#pragma once
// The selected triangle: its vertices, angles, Λ terms, energy and the
// energy gradient at each vertex (the app draws those as arrows).
#include "optim/worker/snapshot2.h"
#include "ui/panels/ui_commands.h"

namespace vdt::ui {

// Draws into the current window. Edits view.selectedTriangle (typed index)
// and view.showGradients. `s` may be null.
void drawInspectorPanel2(const Snapshot2* s, ViewSettings2& view);

} // namespace vdt::ui
