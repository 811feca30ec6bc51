#include "render/view/view3.h"

#include <glm/common.hpp>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vdt::render {
namespace {

const glm::dvec3 kWorldUp{0.0, 0.0, 1.0};

double aspectOf(int width, int height) {
  return width > 0 && height > 0 ? static_cast<double>(width) / height : 1.0;
}

} // namespace

void View3::fit(const Box3& box, int width, int height, double marginPx) {
  fit(box, width, height, PixelRect::whole(width, height), marginPx);
}

void View3::fit(const Box3& box, int width, int height, const PixelRect& area, double marginPx) {
  const double w = std::max(width, 1), h = std::max(height, 1);
  lensShift = {2.0 * area.center().x / w - 1.0, 1.0 - 2.0 * area.center().y / h};
  if (box.empty()) {
    target = glm::dvec3(0.0);
    sceneRadius = 1.0;
    distance = 4.0;
    return;
  }
  target = box.center();
  const double radius = 0.5 * glm::length(box.size());
  sceneRadius = radius > 0.0 ? radius : 1.0;
  // Half the usable area in normalised device units, and the slopes that
  // reach its edges.
  const double halfX = std::max(area.width - 2.0 * marginPx, 1.0) / w;
  const double halfY = std::max(area.height - 2.0 * marginPx, 1.0) / h;
  const double tanY = std::tan(glm::radians(fovYDeg) * 0.5);
  const double tanX = tanY * aspectOf(width, height);
  const glm::dvec3 r = right(), u = up(), back = -forward();
  // A corner at camera coordinates (x, y, z) relative to the target (z
  // towards the eye) is d - z in front of an eye at distance d, and shows at
  // x / ((d - z) tanX) in device units: each corner bounds d from below.
  glm::dvec3 q[8];
  double d = 0.0;
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 c = box.corner(k) - target;
    q[k] = {glm::dot(c, r), glm::dot(c, u), glm::dot(c, back)};
    d = std::max({d, q[k].z + std::abs(q[k].x) / (tanX * halfX), q[k].z + std::abs(q[k].y) / (tanY * halfY),
                  q[k].z + 0.05 * sceneRadius});
  }
  if (!(d > 0.0)) {
    distance = 4.0 * sceneRadius;
    return;
  }
  // That distance frames the corners symmetrically about the target, but
  // in perspective their picture is not centred on it (the near half looks
  // larger): centre the picture of the box with the lens shift and move in
  // until it fills the area. Its size goes about as 1/d, so a few steps of
  // d *= size / room converge; the last check keeps every corner inside.
  const double nearest = std::max({q[0].z, q[1].z, q[2].z, q[3].z, q[4].z, q[5].z, q[6].z, q[7].z});
  glm::dvec2 lo{0.0}, hi{0.0};
  auto measure = [&](double dist) {
    lo = glm::dvec2(std::numeric_limits<double>::infinity());
    hi = -lo;
    for (const auto& c : q) {
      const glm::dvec2 ndc{c.x / ((dist - c.z) * tanX), c.y / ((dist - c.z) * tanY)};
      lo = glm::min(lo, ndc);
      hi = glm::max(hi, ndc);
    }
    return std::max((hi.x - lo.x) / (2.0 * halfX), (hi.y - lo.y) / (2.0 * halfY));
  };
  const double closest = nearest + 0.05 * sceneRadius;
  for (int step = 0; step < 8; ++step)
    d = std::max(closest, d * measure(d));
  for (int step = 0; step < 64 && measure(d) > 1.0; ++step)
    d *= 1.01;
  distance = d;
  lensShift -= 0.5 * (lo + hi);
}

void View3::orbit(double dYawDeg, double dPitchDeg) {
  if (!std::isfinite(dYawDeg) || !std::isfinite(dPitchDeg))
    return;
  yawDeg = std::remainder(yawDeg + dYawDeg, 360.0);
  pitchDeg = std::clamp(pitchDeg + dPitchDeg, -kMaxPitch, kMaxPitch);
}

void View3::pan(const glm::dvec2& deltaPx, int height) {
  if (height <= 0 || !std::isfinite(deltaPx.x) || !std::isfinite(deltaPx.y))
    return;
  // Mesh units per pixel at the target's depth.
  const double unitsPerPixel = 2.0 * distance * std::tan(glm::radians(fovYDeg) * 0.5) / height;
  target += (-deltaPx.x * right() + deltaPx.y * up()) * unitsPerPixel;
}

void View3::zoom(double factor) {
  if (!(factor > 0.0) || !std::isfinite(factor))
    return;
  distance = std::max(distance / factor, 1e-9 * sceneRadius);
}

glm::dvec3 View3::eye() const {
  return target - distance * forward();
}

glm::dvec3 View3::forward() const {
  const double y = glm::radians(yawDeg), p = glm::radians(pitchDeg);
  return -glm::dvec3(std::cos(p) * std::cos(y), std::cos(p) * std::sin(y), std::sin(p));
}

glm::dvec3 View3::right() const {
  return glm::normalize(glm::cross(forward(), kWorldUp));
}

glm::dvec3 View3::up() const {
  return glm::cross(right(), forward());
}

glm::dmat4 View3::viewMatrix() const {
  return glm::lookAt(eye(), target, up());
}

glm::dvec2 View3::depthRange() const {
  const double r = std::max(sceneRadius, 1e-300);
  // The scene sphere, twice as large: panning moves the target off its
  // centre. The near/far ratio stays below 10^4, well inside a 24-bit
  // depth buffer's precision.
  const double farPlane = distance + 2.0 * r;
  const double nearPlane = std::max(distance - 2.0 * r, farPlane * 1e-4);
  return {nearPlane, farPlane};
}

glm::dmat4 View3::projectionMatrix(int width, int height) const {
  const glm::dvec2 range = depthRange();
  const glm::dmat4 lens = glm::translate(glm::dmat4(1.0), glm::dvec3(lensShift, 0.0));
  return lens * glm::perspective(glm::radians(fovYDeg), aspectOf(width, height), range.x, range.y);
}

glm::dvec3 View3::project(const glm::dvec3& p, int width, int height) const {
  const glm::dvec4 clip = projectionMatrix(width, height) * viewMatrix() * glm::dvec4(p, 1.0);
  const double depth = glm::dot(p - eye(), forward());
  const double x = clip.x / clip.w, y = clip.y / clip.w;
  return {(x + 1.0) * 0.5 * width, (1.0 - y) * 0.5 * height, depth};
}

} // namespace vdt::render
