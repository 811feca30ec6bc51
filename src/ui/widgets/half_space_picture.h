#pragma once
// The ideal tetrahedron over a triangle in the upper half-space model
// (optim/energy/ideal_tetrahedron.h), drawn with ImGui's draw list: the
// triangle on the boundary plane with its circumcircle, the hemisphere over
// the circle, the three vertical walls over the edges, the floor face on
// the hemisphere, the dihedral angles labelled at the vertical edges. A drag
// on the picture turns it.
#include "optim/energy/ideal_tetrahedron.h"

#include <imgui.h>

namespace vdt::ui {

struct HalfSpaceCamera {
  float yawDeg = -35.0f;
  float pitchDeg = 22.0f; // above the plane, within [3, 89]
};

// Screen position (x right, y down, in units of the picture's half size)
// and depth (larger: nearer) of a point of the picture seen from `camera`:
// an orthographic view turned by yaw about the vertical, tilted by pitch.
ImVec2 halfSpaceProject(const HalfSpaceCamera& camera, const glm::dvec3& p, float* depth = nullptr);

// Draws the picture in a canvas of `size` (a width or height <= 0 takes what
// is left). The labels name the angles after the triangle's vertices.
void drawHalfSpacePicture(const char* id, const IdealTetrahedron& t, const unsigned (&vertices)[3],
                          HalfSpaceCamera& camera, ImVec2 size);

} // namespace vdt::ui
