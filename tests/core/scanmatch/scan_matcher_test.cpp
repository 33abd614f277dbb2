#include "core/scanmatch/scan_matcher.h"

#include <gtest/gtest.h>

#include "tests/core/scanmatch/scan_world_helpers.h"

namespace parkmap {
namespace {

struct Case {
  const char* world;
  int beams;
  double fov_deg;
};

test::World world_named(const std::string& name) {
  if (name == "room") return test::room();
  if (name == "car_park") return test::car_park();
  return test::corridor();
}

// The submap holds one scan at `a`; the scan at `b` is matched from a guess 0.3 m and 10 deg off.
ScanMatchResult match_between(const test::World& w, const Pose2& a, const Pose2& b,
                              const Pose2& guess, int beams, double fov_deg,
                              const ScanMatchOptions& o = {}) {
  const double fov = deg2rad(fov_deg);
  LocalSubmap submap(o);
  submap.insert(extract_scan_points(test::cast(w, a, beams, fov, 30.0, 0.01, 1), o), a);
  const ScanMatcher matcher(o);
  return matcher.match(test::cast(w, b, beams, fov, 30.0, 0.01, 2), guess, submap);
}

class RecoversPose : public ::testing::TestWithParam<Case> {};

TEST_P(RecoversPose, FromAGuessThirtyCentimetresAndTenDegreesOff) {
  const Case c = GetParam();
  const test::World w = world_named(c.world);
  const Pose2 a(0.5, -0.5, 0.3);
  const Pose2 b = a * Pose2(0.6, 0.15, deg2rad(8.0));
  for (const Pose2& off : {Pose2(0.3, 0.0, deg2rad(10.0)), Pose2(-0.21, 0.21, deg2rad(-10.0)),
                           Pose2(0.0, -0.3, deg2rad(10.0))}) {
    const Pose2 guess = b * off;
    const ScanMatchResult r = match_between(w, a, b, guess, c.beams, c.fov_deg);
    ASSERT_EQ(r.status, ScanMatchStatus::kAccepted) << to_string(r.status) << " score " << r.score;
    EXPECT_LT((r.pose.translation() - b.translation()).norm(), 0.03);
    EXPECT_LT(std::abs(angle_diff(r.pose.theta, b.theta)), deg2rad(0.3));
    EXPECT_GT(r.score, 0.8);
    // The motion from a, as a pipeline would use it.
    const Pose2 m = r.motion_from(a), truth = a.between(b);
    EXPECT_LT((m.translation() - truth.translation()).norm(), 0.03);
    // A well-constrained match: every std below 3 cm / 0.3 deg.
    EXPECT_LT(std::sqrt(r.covariance(0, 0)), 0.03);
    EXPECT_LT(std::sqrt(r.covariance(1, 1)), 0.03);
    EXPECT_LT(std::sqrt(r.covariance(2, 2)), deg2rad(0.3));
  }
}

INSTANTIATE_TEST_SUITE_P(Worlds, RecoversPose,
                         ::testing::Values(Case{"room", 361, 180.0}, Case{"room", 181, 180.0},
                                           Case{"room", 721, 180.0}, Case{"room", 361, 360.0},
                                           Case{"car_park", 361, 180.0},
                                           Case{"car_park", 181, 180.0}),
                         [](const auto& info) {
                           return std::string(info.param.world) + "_" +
                                  std::to_string(info.param.beams) + "_fov" +
                                  std::to_string(static_cast<int>(info.param.fov_deg));
                         });

TEST(ScanMatcher, CorridorIsDegenerateAlongItsAxis) {
  const test::World w = test::corridor();
  const Pose2 a(0.0, 0.1, 0.2);
  const Pose2 b = a * Pose2(0.8, 0.0, deg2rad(-4.0));
  const Pose2 guess = b * Pose2(0.0, 0.25, deg2rad(8.0));
  const ScanMatchResult r = match_between(w, a, b, guess, 361, 180.0);
  EXPECT_EQ(r.status, ScanMatchStatus::kDegenerate);
  EXPECT_GT(std::abs(r.unconstrained_direction.x()), 0.99);  // the corridor runs along x
  EXPECT_NEAR(r.unconstrained_direction.norm(), 1.0, 1e-9);
  // Across the corridor and in heading the match is still exact...
  EXPECT_NEAR(r.pose.y, b.y, 0.02);
  EXPECT_LT(std::abs(angle_diff(r.pose.theta, b.theta)), deg2rad(0.3));
  // ...along it the pose stays near the guess, and the covariance says so.
  EXPECT_NEAR(r.pose.x, guess.x, 0.1);
  EXPECT_GT(std::sqrt(r.covariance(0, 0)), 0.3);
  EXPECT_LT(std::sqrt(r.covariance(1, 1)), 0.02);
  EXPECT_GT(r.covariance(0, 0), 100.0 * r.covariance(1, 1));
}

TEST(ScanMatcher, EmptyAndAllMaxRangeScansHaveTooFewPoints) {
  const ScanMatchOptions o;
  LocalSubmap submap(o);
  const Pose2 a(0.5, -0.5, 0.3);
  submap.insert(extract_scan_points(test::cast(test::room(), a), o), a);
  const ScanMatcher matcher(o);

  LaserScan empty;
  ScanMatchResult r = matcher.match(empty, a, submap);
  EXPECT_EQ(r.status, ScanMatchStatus::kTooFewPoints);
  EXPECT_EQ(r.points, 0);

  const LaserScan far = test::cast(test::World{}, a);  // nothing within range
  ASSERT_EQ(far.size(), 361);
  r = matcher.match(far, a, submap);
  EXPECT_EQ(r.status, ScanMatchStatus::kTooFewPoints);
  EXPECT_FALSE(r.accepted());
  EXPECT_DOUBLE_EQ(r.pose.x, a.x);

  LaserScan nan = test::cast(test::room(), a);
  for (float& x : nan.ranges_m) x = std::numeric_limits<float>::quiet_NaN();
  nan.mark_valid_by_range();
  EXPECT_EQ(matcher.match(nan, a, submap).status, ScanMatchStatus::kTooFewPoints);
}

TEST(ScanMatcher, SingleWallIsDegenerateAlongTheWall) {
  const test::World w = test::single_wall();  // along x at y = 3
  const Pose2 a(0.0, 0.0, 0.5), b = a * Pose2(0.3, 0.1, 0.05);
  const ScanMatchResult r = match_between(w, a, b, b * Pose2(0.1, 0.1, 0.05), 361, 180.0);
  EXPECT_EQ(r.status, ScanMatchStatus::kDegenerate) << to_string(r.status);
  EXPECT_GT(std::abs(r.unconstrained_direction.x()), 0.99);
  EXPECT_NEAR(r.pose.y, b.y, 0.03);
}

TEST(ScanMatcher, FirstScanFindsAnEmptySubmap) {
  const ScanMatchOptions o;
  const LocalSubmap submap(o);
  const Pose2 a(1.0, 2.0, 0.3);
  const ScanMatchResult r = ScanMatcher(o).match(test::cast(test::room(), a), a, submap);
  EXPECT_EQ(r.status, ScanMatchStatus::kEmptySubmap);
  EXPECT_DOUBLE_EQ(r.pose.y, a.y);
}

TEST(ScanMatcher, AScanOfSomewhereElseScoresLow) {
  // The submap is the room; the scan is of the car park: the best pose explains few points.
  const ScanMatchOptions o;
  LocalSubmap submap(o);
  const Pose2 a(0.5, -0.5, 0.3);
  submap.insert(extract_scan_points(test::cast(test::room(), a), o), a);
  const ScanMatchResult r =
      ScanMatcher(o).match(test::cast(test::car_park(), Pose2(3.0, 1.0, 1.0)), a, submap);
  EXPECT_EQ(r.status, ScanMatchStatus::kLowScore);
  EXPECT_LT(r.score, o.min_score);
}

TEST(ScanMatcher, MotionCovarianceIsTheCovarianceInTheStartFrame) {
  ScanMatchResult r;
  r.covariance = Eigen::Vector3d(4.0, 1.0, 0.1).asDiagonal();
  const Eigen::Matrix3d c = r.motion_covariance(Pose2(5.0, 5.0, kPi / 2.0));
  EXPECT_NEAR(c(0, 0), 1.0, 1e-12);  // world y is the start frame's x
  EXPECT_NEAR(c(1, 1), 4.0, 1e-12);
  EXPECT_NEAR(c(2, 2), 0.1, 1e-12);
}

}  // namespace
}  // namespace parkmap
