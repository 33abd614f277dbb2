#include "app/studio/playback_clock.h"

#include <gtest/gtest.h>

#include <cmath>

namespace parkmap::studio {
namespace {

TEST(PlaybackClock, AdvancesAtTheChosenSpeed) {
  PlaybackClock c;
  c.set_speed(4.0, 0.0);
  c.anchor(100.0, 10.0);
  EXPECT_DOUBLE_EQ(c.scan_time_at(10.0), 100.0);
  EXPECT_DOUBLE_EQ(c.scan_time_at(12.5), 110.0);
  c.set_speed(0.25, 12.5);  // re-anchors: no jump
  EXPECT_DOUBLE_EQ(c.scan_time_at(12.5), 110.0);
  EXPECT_DOUBLE_EQ(c.scan_time_at(16.5), 111.0);
}

TEST(PlaybackClock, AsFastAsPossibleIsAlwaysDue) {
  PlaybackClock c;
  c.anchor(5.0, 1.0);
  c.set_speed(0.0, 2.0);
  EXPECT_TRUE(c.as_fast_as_possible());
  EXPECT_TRUE(std::isinf(c.scan_time_at(2.0)));
  // Entering that mode anchored log time 6 (due at wall 2); back to real time from there.
  c.set_speed(1.0, 3.0);
  EXPECT_FALSE(c.as_fast_as_possible());
  EXPECT_DOUBLE_EQ(c.scan_time_at(4.0), 7.0);
}

}  // namespace
}  // namespace parkmap::studio
