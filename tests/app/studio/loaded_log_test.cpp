#include "app/studio/loaded_log.h"

#include <gtest/gtest.h>

#include "core/io/log_open.h"
#include "tests/app/studio/studio_test_helpers.h"

namespace parkmap::studio {
namespace {

TEST(LoadedLog, ReadsEveryRecordWithWorldPosesRelativeToTheFirst) {
  const std::string path = test::temp_dir("loaded_log") + "/room.log";
  test::write_room_log(path, 25);
  auto source = open_log(path);
  int calls = 0;
  const LoadedLog log = load_all(*source, [&](int) { return ++calls > 0; });
  ASSERT_EQ(log.size(), 25);
  EXPECT_EQ(log.stats.skipped, 0);
  ASSERT_EQ(log.odometry_world.size(), 25u);
  // The room log starts at the origin: the world poses are the odometry poses.
  for (const int i : {0, 7, 24}) {
    const Pose2 truth = test::room_record(i).odometry->pose;
    EXPECT_NEAR(log.odometry_world[static_cast<size_t>(i)].x, truth.x, 1e-4);
    EXPECT_NEAR(log.odometry_world[static_cast<size_t>(i)].theta, truth.theta, 1e-4);
  }
  EXPECT_NEAR(log.duration_s(), 2.4, 1e-6);
  EXPECT_EQ(log.index_at_time(100.0), 0);
  EXPECT_EQ(log.index_at_time(100.75), 8);
  EXPECT_EQ(log.index_at_time(1e9), 24);
}

TEST(LoadedLog, WorldFrameIsThePoseOfTheFirstScan) {
  LoadedLog log;
  ScanRecord a = test::room_record(0), b = test::room_record(0);
  a.odometry->pose = Pose2(10.0, 5.0, kPi / 2);
  b.odometry->pose = Pose2(10.0, 7.0, kPi / 2);  // 2 m ahead of the first pose
  append_record(log, a);
  append_record(log, b);
  EXPECT_NEAR(log.odometry_world[0].x, 0.0, 1e-12);
  EXPECT_NEAR(log.odometry_world[1].x, 2.0, 1e-12);
  EXPECT_NEAR(log.odometry_world[1].y, 0.0, 1e-12);
  EXPECT_NEAR(log.odometry_world[1].theta, 0.0, 1e-12);
}

}  // namespace
}  // namespace parkmap::studio
