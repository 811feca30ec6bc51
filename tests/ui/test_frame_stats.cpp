// FrameStats (app/gui/frame_stats.h): frames per second over the session,
// and each new snapshot's time from publication to display, counted once.
#include "app/gui/frame_stats.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace vdt {
namespace {

using namespace std::chrono_literals;

TEST(FrameStats, SaysNothingBeforeTwoFrames) {
  FrameStats s;
  EXPECT_EQ(s.summary(), "");
  s.frameShown({});
  EXPECT_EQ(s.summary(), "");
}

TEST(FrameStats, CountsEachSnapshotOnceWithItsTimeToDisplay) {
  FrameStats s;
  const auto published = FrameStats::Clock::now() - 40ms;
  s.frameShown(published);
  std::this_thread::sleep_for(20ms);
  s.frameShown(published); // the same snapshot drawn again: not a new sample
  s.frameShown({});        // no snapshot shown
  const std::string text = s.summary();
  EXPECT_NE(text.find("1 snapshots shown"), std::string::npos) << text;
  // At least the 40 ms it was published before the first frame.
  const std::size_t at = text.find("snapshots shown, ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_GE(std::stod(text.substr(at + 17)), 40.0) << text;
  // Three frames over at least 20 ms: at most 100 frames per second.
  EXPECT_LE(std::stod(text), 100.0) << text;
}

} // namespace
} // namespace vdt
