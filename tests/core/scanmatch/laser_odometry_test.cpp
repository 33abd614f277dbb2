#include "core/scanmatch/laser_odometry.h"

#include <gtest/gtest.h>

#include "tests/core/scanmatch/scan_world_helpers.h"

namespace parkmap {
namespace {

// A drive through the car park: 0.25 m and up to 3 deg a step, along the aisle and back.
std::vector<Pose2> aisle_drive(int steps) {
  std::vector<Pose2> path{Pose2(-20.0, 0.5, 0.0)};
  for (int i = 1; i < steps; ++i) {
    const double turn = (i % 80) < 60 ? 0.01 * std::sin(0.2 * i) : kPi / 20.0;
    path.push_back(path.back() * Pose2(0.25, 0.0, turn));
  }
  return path;
}

TEST(LaserOdometry, FollowsADriveFromADriftingGuessAndKeepsTheSubmapBounded) {
  ScanMatchOptions o;
  o.submap_scans = 10;
  LaserOdometry odom(o);
  const test::World w = test::car_park();
  const std::vector<Pose2> path = aisle_drive(160);
  Pose2 estimate = path[0];
  int accepted = 0;
  size_t max_cells = 0;
  for (size_t i = 0; i < path.size(); ++i) {
    // The guess: the true motion with 5 % scale error and a heading bias, from the estimate.
    Pose2 guess = estimate;
    if (i > 0) {
      const Pose2 m = path[i - 1].between(path[i]);
      guess = estimate * Pose2(1.05 * m.x, 1.05 * m.y, m.theta + 0.02);
    }
    const ScanMatchResult r = odom.add_scan(
        test::cast(w, path[i], 361, kPi, 30.0, 0.01, static_cast<unsigned>(i)), guess);
    if (i == 0) {
      EXPECT_EQ(r.status, ScanMatchStatus::kEmptySubmap);
    }
    if (r.accepted()) ++accepted;
    estimate = r.pose;
    EXPECT_LE(odom.submap().scan_count(), o.submap_scans);
    EXPECT_EQ(static_cast<int>(odom.submap().poses().size()), odom.submap().scan_count());
    max_cells = std::max(max_cells, static_cast<size_t>(odom.submap().grid().width()) *
                                        static_cast<size_t>(odom.submap().grid().height()));
    if (i >= 10) {
      EXPECT_GE(odom.submap().scan_count(), o.submap_scans / 2);
    }
  }
  EXPECT_GE(accepted, static_cast<int>(path.size()) - 3);
  // Dead reckoning would be metres off; chained matches drift by centimetres.
  EXPECT_LT((estimate.translation() - path.back().translation()).norm(), 0.10);
  EXPECT_LT(std::abs(angle_diff(estimate.theta, path.back().theta)), deg2rad(0.5));
  // Bounded: 10 scans of a 60 x 30 m car park at 5 cm fit in far fewer than 2000 x 2000 cells.
  EXPECT_LT(max_cells, 2000u * 2000u);
  EXPECT_FALSE(odom.submap().points().empty());
}

TEST(LaserOdometry, ScansWithoutReturnsChangeNothingAndLowScoresRestartTheSubmap) {
  ScanMatchOptions o;
  o.max_consecutive_rejections = 2;
  LaserOdometry odom(o);
  const Pose2 a(0.5, -0.5, 0.3);
  odom.add_scan(test::cast(test::room(), a), a);
  EXPECT_EQ(odom.submap().scan_count(), 1);
  EXPECT_EQ(odom.add_scan(LaserScan{}, a).status, ScanMatchStatus::kTooFewPoints);
  EXPECT_EQ(odom.submap().scan_count(), 1);
  const LaserScan elsewhere = test::cast(test::car_park(), Pose2(3.0, 1.0, 1.0));
  EXPECT_EQ(odom.add_scan(elsewhere, a).status, ScanMatchStatus::kLowScore);
  EXPECT_EQ(odom.consecutive_rejections(), 1);
  EXPECT_EQ(odom.submap().scan_count(), 1);
  const ScanMatchResult r = odom.add_scan(elsewhere, a);
  EXPECT_EQ(r.status, ScanMatchStatus::kLowScore);
  EXPECT_DOUBLE_EQ(r.pose.x, a.x);  // the prediction is the pose to use
  EXPECT_EQ(odom.consecutive_rejections(), 0);
  EXPECT_EQ(odom.submap().scan_count(), 1);  // restarted from the last scan
  EXPECT_EQ(odom.add_scan(elsewhere, a).status, ScanMatchStatus::kAccepted);
}

}  // namespace
}  // namespace parkmap
