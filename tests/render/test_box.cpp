// Box<N> (render/view/box.h), the bounding box both views frame: empty until
// a point is added, in every coordinate; corners by bit; the whole picture as
// a PixelRect.
#include "render/view/box.h"

#include <gtest/gtest.h>

#include <array>

namespace vdt::render {
namespace {

TEST(Box, EmptyWhileAnyCoordinateIsReversed) {
  EXPECT_TRUE(Box2{}.empty());
  EXPECT_TRUE(Box3{}.empty());
  Box3 b = Box3::of(std::array{glm::dvec3(0, 0, 0), glm::dvec3(1, 2, 3)});
  ASSERT_FALSE(b.empty());
  b.lo.z = 4.0; // x and y still span a range: only z is reversed
  EXPECT_TRUE(b.empty());
  EXPECT_EQ(b.size(), glm::dvec3(0.0));
}

TEST(Box, CornerBitsChooseTheHighCoordinates) {
  const Box3 b = Box3::of(std::array{glm::dvec3(-1, 2, 5), glm::dvec3(3, 0, 4)});
  EXPECT_EQ(b.lo, glm::dvec3(-1, 0, 4));
  EXPECT_EQ(b.hi, glm::dvec3(3, 2, 5));
  EXPECT_EQ(b.corner(0), b.lo);
  EXPECT_EQ(b.corner(7), b.hi);
  EXPECT_EQ(b.corner(1), glm::dvec3(3, 0, 4));
  EXPECT_EQ(b.corner(6), glm::dvec3(-1, 2, 5));
  const Box2 s = Box2::of(std::array{glm::dvec2(1, 1), glm::dvec2(2, 3)});
  EXPECT_EQ(s.corner(2), glm::dvec2(1, 3));
  EXPECT_EQ(s.center(), glm::dvec2(1.5, 2.0));
}

TEST(PixelRect, WholeIsThePicture) {
  const PixelRect r = PixelRect::whole(640, 480);
  EXPECT_EQ(r.x, 0.0);
  EXPECT_EQ(r.y, 0.0);
  EXPECT_EQ(r.width, 640.0);
  EXPECT_EQ(r.height, 480.0);
  EXPECT_EQ(r.center(), glm::dvec2(320.0, 240.0));
}

} // namespace
} // namespace vdt::render
