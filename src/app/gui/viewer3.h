#pragma once
// The 3D visualiser: the window of viewer.h over the 3D optimisation thread,
// with an orbit camera (left drag orbits, right or middle drag pans, the
// wheel zooms), the tet mesh drawn by render/draw/mesh_renderer3.h into the
// panels' mesh area and the panels of ui/panels/panels3.h. runViewer opens it for
// 3D scenes (a 3D file, --dim 3, a 3D domain) through runView3 (viewer.h).
#include "app/gui/viewer.h"

namespace vdt {

// What `vdt` says when it has no display and the scene is 3D.
extern const char* const kNoDisplay3;

} // namespace vdt
