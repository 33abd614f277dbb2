// Scan matching as the pipeline's motion (slam.motion; issue 17) on ray-cast worlds with a known
// path: laser only it tracks the path where the random walk stays behind, fused it removes most
// of a drifting odometry's error, and a scan without returns is rejected, passed at the last
// velocity and counted.
#include "core/pipeline/laser_motion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "core/pipeline/motion_source.h"
#include "core/pipeline/pipeline.h"
#include "core/pipeline/run_stats.h"
#include "tests/core/scanmatch/scan_world_helpers.h"

namespace parkmap {
namespace {

// An S-shaped drive along the car park's aisle: 0.04 m per scan, heading swinging +-0.2 rad.
Pose2 truth_at(int k) {
  const double s = 0.04 * k;
  return {-20.0 + s, 0.5 * std::sin(s / 4.0), 0.125 * std::cos(s / 4.0)};
}

// Odometry with 3 % scale error and 0.02 rad/m heading bias, integrated from the true steps.
class DriftingOdometry {
 public:
  Odometry next(int k) {
    if (k > 0) {
      const Pose2 d = truth_at(k - 1).between(truth_at(k));
      const double dist = std::hypot(d.x, d.y);
      pose_ = pose_ * Pose2(1.03 * d.x, 1.03 * d.y, d.theta + 0.02 * dist);
    }
    return {0.05 * k, pose_};
  }

 private:
  Pose2 pose_;
};

LaserScan scan_at(int k) {
  LaserScan s = test::cast(test::car_park(), truth_at(k), 361, M_PI, 30.0, 0.01,
                           static_cast<unsigned>(k + 1));
  s.t_s = 0.05 * k;
  return s;
}

double position_error(const Pose2& a, const Pose2& b) {
  return (a.translation() - b.translation()).norm();
}

// The pipeline's pose error at the end of `scans` steps (world = first truth pose's frame).
double end_error(int motion, bool with_odometry, int scans, RunStats* stats = nullptr) {
  Params p;
  p.slam.motion = motion;
  p.slam.particles = 30;
  Pipeline pipeline(p);
  DriftingOdometry odo;
  for (int k = 0; k < scans; ++k) {
    std::optional<Odometry> o;
    if (with_odometry) o = odo.next(k);
    const auto frame = pipeline.step(scan_at(k), o);
    if (stats) stats->add(*frame);
  }
  const Pose2 truth = truth_at(0).between(truth_at(scans - 1));
  return position_error(pipeline.slam().predicted_mean_pose(), truth);
}

TEST(LaserMotion, LaserOnlyFollowsThePathFarCloserThanTheRandomWalk) {
  const double walk = end_error(static_cast<int>(MotionSource::kOdometry), false, 200);
  const double laser = end_error(static_cast<int>(MotionSource::kScanMatching), false, 200);
  EXPECT_GT(walk, 0.2);  // the vehicles alone drag the random walk along, loosely
  EXPECT_LT(laser, 0.1);
  EXPECT_LT(laser, 0.3 * walk) << "laser " << laser << " walk " << walk;
}

TEST(LaserMotion, FusedRemovesMostOfADriftingOdometrysError) {
  const double odometry = end_error(static_cast<int>(MotionSource::kOdometry), true, 200);
  const double fused = end_error(static_cast<int>(MotionSource::kFused), true, 200);
  EXPECT_GT(odometry, 0.2);
  EXPECT_LT(fused, 0.5 * odometry);
  EXPECT_LT(fused, 0.15);
}

TEST(LaserMotion, LaserOnlyInsertsIntoTheSubmapEverySoFarWhenAsked) {
  ScanMatchOptions o;
  LaserMotion every(o, SlamOptions{});
  o.laser_only_insert_m = 0.1;  // 0.04 m per scan: scans 0, 3, 6 and 9 go in
  o.laser_only_insert_rad = 0.05;
  LaserMotion spaced(o, SlamOptions{});
  for (int k = 0; k < 10; ++k) {
    every.laser_only(scan_at(k));
    EXPECT_TRUE(spaced.laser_only(scan_at(k)).used || k == 0);
  }
  EXPECT_EQ(every.odometry().submap().scan_count(), 10);
  EXPECT_EQ(spaced.odometry().submap().scan_count(), 4);
  EXPECT_LT(position_error(spaced.pose(), truth_at(0).between(truth_at(9))), 0.02);
}

TEST(LaserMotion, AScanWithoutReturnsIsRejectedContinuesAtTheLastVelocityAndIsCounted) {
  LaserMotion m(ScanMatchOptions{}, SlamOptions{});
  EXPECT_EQ(m.laser_only(scan_at(0)).match.status, ScanMatchStatus::kEmptySubmap);
  for (int k = 1; k < 6; ++k) EXPECT_TRUE(m.laser_only(scan_at(k)).used);
  LaserScan empty = scan_at(6);
  for (auto& r : empty.ranges_m) r = static_cast<float>(empty.max_range_m);
  empty.mark_valid_by_range();
  const LaserMotionStep step = m.laser_only(empty);
  EXPECT_EQ(step.match.status, ScanMatchStatus::kTooFewPoints);
  EXPECT_FALSE(step.used);
  // The rejected scan moves on at the velocity of the scans before (0.04 m per scan), not held
  // still (which would leave the pose 0.04 m behind).
  ASSERT_TRUE(step.motion.has_value());
  EXPECT_NEAR(step.motion->delta.x, 0.04, 0.005);
  EXPECT_LT(position_error(m.pose(), truth_at(0).between(truth_at(6))), 0.01);
  // Then matching resumes from there.
  const LaserMotionStep next = m.laser_only(scan_at(7));
  EXPECT_TRUE(next.used);
  EXPECT_LT(position_error(m.pose(), truth_at(0).between(truth_at(7))), 0.02);

  Params p;
  p.slam.particles = 10;
  Pipeline pipeline(p);
  RunStats stats;
  for (int k = 0; k < 6; ++k) stats.add(*pipeline.step(k == 3 ? empty : scan_at(k), std::nullopt));
  const auto j = stats.to_json(1.0, 0).at("scan_matching");
  EXPECT_EQ(j.at("matches"), 6);
  EXPECT_EQ(j.at("rejected").at("too_few_points"), 1);
  EXPECT_EQ(j.at("rejected").at("empty_submap"), 1);
  EXPECT_EQ(j.at("used"), 4);
}

}  // namespace
}  // namespace parkmap
