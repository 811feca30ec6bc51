#pragma once
// The 3D visualiser: the window of viewer.h over the 3D optimisation thread,
// with an orbit camera (left drag orbits, right or middle drag pans, the
// wheel zooms), the tet mesh drawn by render/mesh_renderer3.h into the
// panels' mesh area and the panels of ui/panels3d.h. runViewer hands 3D
// scenes (a 3D file, --dim 3, a 3D domain) to runViewer3.
#include "viewer.h"

namespace vdt {

// Returns the exit code. Without a display it says so and returns 2.
int runViewer3(const ViewerOptions& options);

} // namespace vdt
