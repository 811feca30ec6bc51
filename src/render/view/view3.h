#pragma once
// The 3D camera: an orbit camera looking at a target point from a distance,
// placed by two angles (the ParaView / Polyscope "turntable" model), with a
// perspective lens. Pure math, no GL.
//
// Axes: z is up. The camera sits at target + distance * (cos p cos y,
// cos p sin y, sin p) for yaw y and pitch p: yaw 0 looks along -x (y to the
// right on screen), yaw 90 along -y; pitch > 0 looks down from above.
// Pixel coordinates are those of View2: x to the right, y downwards, (0, 0)
// the top-left corner of the picture.
#include "render/view/box.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace vdt::render {

struct View3 {
  glm::dvec3 target{0.0};
  double distance = 4.0; // eye to target
  double yawDeg = 30.0;
  double pitchDeg = 20.0; // kept within [-kMaxPitch, kMaxPitch]
  double fovYDeg = 30.0;  // vertical field of view
  // Moves the picture of the target away from the picture's centre, in
  // normalised device units (2 = the whole width or height): frames the mesh
  // beside the colour bar without shifting the orbit's centre.
  glm::dvec2 lensShift{0.0};
  // Radius of the scene around the target, for the near and far planes.
  double sceneRadius = 1.0;

  static constexpr double kMaxPitch = 89.0; // at 90 the up vector is undefined

  // Orbits around the box centre at the current angles and sets the
  // distance so that all 8 corners lie in the picture, marginPx from its
  // edges (exact for the perspective, not a bounding-sphere estimate).
  void fit(const Box3& box, int width, int height, double marginPx = 0.0);
  // The same, framing the box inside a part of the picture (e.g. left of the
  // colour bar): lensShift puts the target at the area's centre.
  void fit(const Box3& box, int width, int height, const PixelRect& area, double marginPx);

  // Turns the camera around the target by the angles (degrees); the pitch
  // stops short of the poles. The distance to the target is unchanged.
  void orbit(double dYawDeg, double dPitchDeg);
  // Moves the target so that the scene follows a mouse drag of deltaPx
  // pixels (exactly so for points at the target's depth).
  void pan(const glm::dvec2& deltaPx, int height);
  // Divides the distance by `factor` (> 1 moves closer); ignores factors that
  // are not positive and finite.
  void zoom(double factor);

  glm::dvec3 eye() const;
  glm::dvec3 forward() const; // unit, from the eye towards the target
  glm::dvec3 right() const;   // unit, screen x
  glm::dvec3 up() const;      // unit, screen y upwards

  glm::dmat4 viewMatrix() const;
  // Perspective for a width x height picture, lens shift included.
  glm::dmat4 projectionMatrix(int width, int height) const;
  // Near and far plane distances: the scene sphere plus slack, never behind
  // the eye.
  glm::dvec2 depthRange() const;

  // Pixel position (x, y) and the depth in front of the eye (z; <= 0: behind
  // it, the pixel is then meaningless) of a mesh point.
  glm::dvec3 project(const glm::dvec3& p, int width, int height) const;
};

} // namespace vdt::render
