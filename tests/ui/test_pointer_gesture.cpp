// Clicks and drags in the mesh views: a press released near where it went
// down is a click and moves nothing; beyond the slop it is a drag that moves
// the view by the whole way from the press, and never picks.
#include "ui/widgets/pointer_gesture.h"

#include <gtest/gtest.h>

namespace vdt::ui {
namespace {

using glm::dvec2;

TEST(PointerGesture, AStillPressIsAClick) {
  PointerGesture g;
  g.press(0, {100, 50});
  EXPECT_TRUE(g.active());
  PointerGesture::Step s = g.update({100, 50}, true);
  EXPECT_EQ(s.drag, dvec2(0.0));
  EXPECT_FALSE(s.ended);
  s = g.update({100, 50}, false);
  EXPECT_TRUE(s.ended);
  EXPECT_TRUE(s.click);
  EXPECT_FALSE(g.active());
}

TEST(PointerGesture, AShakyClickWithinTheSlopMovesNothing) {
  PointerGesture g;
  g.press(0, {100, 50});
  double moved = 0.0;
  for (const dvec2 at : {dvec2(101, 51), dvec2(102, 48), dvec2(98, 52), dvec2(100, 52)})
    moved += glm::length(g.update(at, true).drag);
  EXPECT_EQ(moved, 0.0);
  EXPECT_FALSE(g.dragging());
  EXPECT_TRUE(g.update({101, 50}, false).click);
}

TEST(PointerGesture, ADragMovesTheWholeWayAndDoesNotPick) {
  PointerGesture g;
  g.press(1, {10, 10});
  EXPECT_EQ(g.update({12, 10}, true).drag, dvec2(0.0));  // still within the slop
  EXPECT_EQ(g.update({15, 10}, true).drag, dvec2(5, 0)); // beyond: the way from the press
  EXPECT_TRUE(g.dragging());
  EXPECT_EQ(g.update({15, 30}, true).drag, dvec2(0, 20));
  const PointerGesture::Step end = g.update({14, 30}, false); // the last movement counts too
  EXPECT_EQ(end.drag, dvec2(-1, 0));
  EXPECT_TRUE(end.ended);
  EXPECT_FALSE(end.click);
  EXPECT_EQ(g.button(), -1);
}

TEST(PointerGesture, ADragBackToThePressIsStillNotAClick) {
  PointerGesture g;
  g.press(0, {0, 0});
  dvec2 sum(0.0);
  for (const dvec2 at : {dvec2(20, 0), dvec2(0, 0)})
    sum += g.update(at, true).drag;
  EXPECT_EQ(sum, dvec2(0.0)); // the view is back where it was
  EXPECT_FALSE(g.update({0, 0}, false).click);
}

TEST(PointerGesture, OneGestureAtATime) {
  PointerGesture g;
  g.press(0, {0, 0});
  g.press(2, {50, 50}); // another button during the drag is ignored
  EXPECT_EQ(g.button(), 0);
  EXPECT_EQ(g.update({10, 0}, true).drag, dvec2(10, 0));
  g.cancel();
  EXPECT_FALSE(g.active());
  EXPECT_FALSE(g.update({20, 0}, false).ended); // nothing active: nothing happens
}

} // namespace
} // namespace vdt::ui
