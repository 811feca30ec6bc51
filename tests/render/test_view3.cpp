// The orbit camera: framing, orbiting, panning, zooming, projecting.
#include "render/view/view3.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

using namespace vdt::render;

namespace {

Box3 box(glm::dvec3 lo, glm::dvec3 hi) {
  return Box3::of(std::array{lo, hi});
}

// Largest distance by which a corner leaves the rectangle shrunk by margin
// (<= 0: all inside) and the smallest gap to its edges over all corners.
struct Fit {
  double worstOutside = -1e300;
  double tightest = 1e300;
};
Fit corners(const View3& v, const Box3& b, int w, int h, const PixelRect& area, double margin) {
  Fit f;
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 p = v.project(b.corner(k), w, h);
    EXPECT_GT(p.z, 0.0) << "corner " << k << " behind the eye";
    const double gaps[4] = {p.x - (area.x + margin), (area.x + area.width - margin) - p.x,
                            p.y - (area.y + margin), (area.y + area.height - margin) - p.y};
    for (double g : gaps) {
      f.worstOutside = std::max(f.worstOutside, -g);
      f.tightest = std::min(f.tightest, g);
    }
  }
  return f;
}

} // namespace

TEST(View3, FitToPutsAllCornersInsideThePicture) {
  const Box3 boxes[] = {box({0, 0, 0}, {1, 1, 1}), box({-5, 2, 10}, {-4, 8, 10.5}),
                        box({1e6, 1e6, 0}, {1e6 + 2, 1e6 + 1, 3})};
  const double angles[][2] = {{30, 20}, {0, 0}, {-120, 60}, {200, -45}, {90, 89}};
  const int sizes[][2] = {{400, 300}, {300, 500}, {1280, 800}};
  for (const Box3& b : boxes)
    for (const auto& a : angles)
      for (const auto& s : sizes) {
        View3 v;
        v.yawDeg = a[0];
        v.pitchDeg = a[1];
        const double margin = 12.0;
        v.fit(b, s[0], s[1], margin);
        const PixelRect whole{0, 0, static_cast<double>(s[0]), static_cast<double>(s[1])};
        const Fit f = corners(v, b, s[0], s[1], whole, margin);
        SCOPED_TRACE(testing::Message() << "yaw " << a[0] << " pitch " << a[1] << " " << s[0] << "x" << s[1]);
        EXPECT_LE(f.worstOutside, 1e-6);
        // Tight: some corner reaches the margin (within 1% of the picture).
        EXPECT_LT(f.tightest, 0.01 * std::max(s[0], s[1]));
        // The orbit centre is the box's centre.
        EXPECT_LT(glm::length(v.target - b.center()), 1e-9 * (1.0 + glm::length(b.center())));
      }
}

TEST(View3, FitToAPartOfThePicture) {
  const Box3 b = box({0, 0, 0}, {2, 1, 1});
  const int w = 800, h = 500;
  const PixelRect area{0, 40, 600, 460}; // left of a legend, below a title
  View3 v;
  v.fit(b, w, h, area, 20.0);
  const Fit f = corners(v, b, w, h, area, 20.0);
  EXPECT_LE(f.worstOutside, 1e-6);
  EXPECT_LT(f.tightest, 5.0);
  // Centred in the area: the picture of the box has equal gaps on opposite sides.
  double lo = 1e300, hi = -1e300;
  for (int k = 0; k < 8; ++k) {
    const double x = v.project(b.corner(k), w, h).x;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  EXPECT_NEAR(lo - area.x, area.x + area.width - hi, 1.0);
}

TEST(View3, OrbitKeepsTheDistanceAndClampsThePitch) {
  View3 v;
  v.fit(box({0, 0, 0}, {1, 1, 1}), 400, 300);
  const double d = v.distance;
  const glm::dvec3 target = v.target;
  for (int i = 0; i < 20; ++i) {
    v.orbit(37.0, 13.0);
    EXPECT_NEAR(glm::length(v.eye() - v.target), d, 1e-9 * d);
    EXPECT_EQ(v.target, target);
    EXPECT_LE(v.pitchDeg, View3::kMaxPitch);
    EXPECT_TRUE(std::isfinite(v.viewMatrix()[0][0]));
  }
  EXPECT_DOUBLE_EQ(v.pitchDeg, View3::kMaxPitch);
  v.orbit(0.0, -500.0);
  EXPECT_DOUBLE_EQ(v.pitchDeg, -View3::kMaxPitch);
  // A full turn of yaw comes back to the same eye.
  const glm::dvec3 eye = v.eye();
  v.orbit(360.0, 0.0);
  EXPECT_LT(glm::length(v.eye() - eye), 1e-9 * d);
}

TEST(View3, ZoomScalesTheDistance) {
  View3 v;
  v.distance = 10.0;
  v.zoom(2.0);
  EXPECT_DOUBLE_EQ(v.distance, 5.0);
  v.zoom(0.25);
  EXPECT_DOUBLE_EQ(v.distance, 20.0);
  for (double bad : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    v.zoom(bad);
    EXPECT_DOUBLE_EQ(v.distance, 20.0);
  }
  // Zooming in makes the picture of a segment at the target larger.
  const glm::dvec3 a = v.target, b = v.target + v.right();
  const double before = glm::length(glm::dvec2(v.project(b, 400, 300) - v.project(a, 400, 300)));
  v.zoom(2.0);
  const double after = glm::length(glm::dvec2(v.project(b, 400, 300) - v.project(a, 400, 300)));
  EXPECT_NEAR(after / before, 2.0, 1e-9);
}

TEST(View3, FrameIsOrthonormalAndFollowsTheConventions) {
  View3 v;
  v.target = {1, 2, 3};
  v.distance = 5;
  for (double yaw : {0.0, 30.0, 145.0, -80.0})
    for (double pitch : {-60.0, 0.0, 20.0, 89.0}) {
      v.yawDeg = yaw;
      v.pitchDeg = pitch;
      const glm::dvec3 f = v.forward(), r = v.right(), u = v.up();
      EXPECT_NEAR(glm::length(f), 1.0, 1e-12);
      EXPECT_NEAR(glm::length(r), 1.0, 1e-12);
      EXPECT_NEAR(glm::length(u), 1.0, 1e-12);
      EXPECT_NEAR(glm::dot(f, r), 0.0, 1e-12);
      EXPECT_NEAR(glm::dot(f, u), 0.0, 1e-12);
      EXPECT_NEAR(glm::dot(r, u), 0.0, 1e-12);
      EXPECT_GE(u.z, 0.0); // z is up on screen
      // The view matrix takes the eye to the origin and the target onto -z.
      const glm::dvec4 e = v.viewMatrix() * glm::dvec4(v.eye(), 1.0);
      const glm::dvec4 t = v.viewMatrix() * glm::dvec4(v.target, 1.0);
      EXPECT_NEAR(glm::length(glm::dvec3(e)), 0.0, 1e-9);
      EXPECT_NEAR(t.z, -5.0, 1e-9);
      // The target is at the picture's centre; points to the right and up land there.
      const glm::dvec3 c = v.project(v.target, 400, 300);
      EXPECT_NEAR(c.x, 200.0, 1e-6);
      EXPECT_NEAR(c.y, 150.0, 1e-6);
      EXPECT_NEAR(c.z, 5.0, 1e-9);
      EXPECT_GT(v.project(v.target + 0.1 * r, 400, 300).x, 200.0);
      EXPECT_LT(v.project(v.target + 0.1 * u, 400, 300).y, 150.0); // y down in pixels
    }
  // Yaw 0, pitch 0: looking along -x with +y to the right.
  v.yawDeg = 0;
  v.pitchDeg = 0;
  EXPECT_NEAR(glm::length(v.forward() - glm::dvec3(-1, 0, 0)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(v.right() - glm::dvec3(0, 1, 0)), 0.0, 1e-12);
  // Pitch > 0 looks down.
  v.pitchDeg = 20;
  EXPECT_LT(v.forward().z, 0.0);
}

TEST(View3, PanMovesTheSceneWithTheDrag) {
  View3 v;
  v.fit(box({0, 0, 0}, {1, 1, 1}), 400, 300);
  const glm::dvec3 p = v.target; // at the target's depth
  const glm::dvec3 before = v.project(p, 400, 300);
  const double d = v.distance;
  v.pan({30.0, -12.0}, 300);
  const glm::dvec3 after = v.project(p, 400, 300);
  EXPECT_NEAR(after.x - before.x, 30.0, 1e-6);
  EXPECT_NEAR(after.y - before.y, -12.0, 1e-6);
  EXPECT_DOUBLE_EQ(v.distance, d);
}

TEST(View3, DepthRangeHoldsTheScene) {
  View3 v;
  const Box3 b = box({0, 0, 0}, {3, 1, 2});
  v.fit(b, 640, 480);
  const glm::dvec2 range = v.depthRange();
  EXPECT_GT(range.x, 0.0);
  for (int k = 0; k < 8; ++k) {
    const double depth = v.project(b.corner(k), 640, 480).z;
    EXPECT_GT(depth, range.x);
    EXPECT_LT(depth, range.y);
  }
  // Zoomed in past the scene, the near plane stays in front of the eye.
  v.zoom(100.0);
  EXPECT_GT(v.depthRange().x, 0.0);
  EXPECT_LT(v.depthRange().x, v.distance);
}

TEST(View3, EmptyOrPointBoxesGiveAUsableView) {
  View3 v;
  v.fit(Box3{}, 400, 300);
  EXPECT_GT(v.distance, 0.0);
  Box3 point;
  point.add({2, 3, 4});
  v.fit(point, 400, 300);
  EXPECT_GT(v.distance, 0.0);
  EXPECT_TRUE(std::isfinite(v.distance));
  const glm::dvec3 c = v.project({2, 3, 4}, 400, 300);
  EXPECT_NEAR(c.x, 200.0, 1e-6);
  EXPECT_NEAR(c.y, 150.0, 1e-6);
}
