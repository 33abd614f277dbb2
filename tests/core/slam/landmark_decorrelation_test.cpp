#include "core/slam/landmark_decorrelation.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/slam/fast_slam.h"
#include "tests/core/slam/synthetic_world_helpers.h"

namespace parkmap {
namespace {

Landmark vehicle_at(double x, double y, double theta, double sigma_along, double sigma_across,
                    double sigma_theta) {
  Landmark lm;
  lm.dim = 3;
  lm.mean = {x, y, theta};
  const Eigen::Matrix2d r = Pose2(0.0, 0.0, theta).rotation();
  Eigen::Matrix2d local = Eigen::Matrix2d::Zero();
  local(0, 0) = sigma_along * sigma_along;
  local(1, 1) = sigma_across * sigma_across;
  lm.cov.topLeftCorner<2, 2>() = r * local * r.transpose();
  lm.cov(2, 2) = sigma_theta * sigma_theta;
  return lm;
}

double std_along(const Landmark& lm, double angle) {
  const Eigen::Vector2d u(std::cos(angle), std::sin(angle));
  return std::sqrt(u.dot(lm.cov.topLeftCorner<2, 2>() * u));
}

TEST(LandmarkDecorrelation, FloorRaisesOnlyTheStdsBelowItInTheLandmarksFrame) {
  const double th = 0.6;
  Landmark lm = vehicle_at(3.0, 4.0, th, 0.02, 0.5, 0.001);
  apply_covariance_floor(lm, 0.1, 0.07, 0.015);
  EXPECT_NEAR(std_along(lm, th), 0.1, 1e-12);              // raised to the floor
  EXPECT_NEAR(std_along(lm, th + kPi / 2.0), 0.5, 1e-12);  // above its floor: kept
  EXPECT_NEAR(std::sqrt(lm.cov(2, 2)), 0.015, 1e-12);
  EXPECT_NEAR((lm.cov - lm.cov.transpose()).norm(), 0.0, 1e-15);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(lm.cov).eigenvalues().minCoeff(), 0.0);
  // Zero floors leave it untouched.
  const Landmark before = lm;
  apply_covariance_floor(lm, 0.0, 0.0, 0.0);
  EXPECT_EQ(lm.cov, before.cov);
}

TEST(LandmarkDecorrelation, ViewChangeCombinesBearingAndLogRange) {
  const Landmark lm = vehicle_at(0.0, 0.0, 0.0, 0.1, 0.1, 0.01);
  const LandmarkView a = view_of(lm, {10.0, 0.0});
  EXPECT_NEAR(a.bearing_rad, 0.0, 1e-12);
  EXPECT_NEAR(a.range_m, 10.0, 1e-12);
  // Same range, bearing 0.1 rad apart.
  const LandmarkView b = view_of(lm, {10.0 * std::cos(0.1), 10.0 * std::sin(0.1)});
  EXPECT_NEAR(view_change_rad(a, b), 0.1, 1e-12);
  // Same bearing, range halved: log 2.
  const LandmarkView c = view_of(lm, {5.0, 0.0});
  EXPECT_NEAR(view_change_rad(a, c), std::log(2.0), 1e-12);
  // Bearings either side of +-pi are close.
  const LandmarkView d = view_of(lm, {-10.0, 0.01});
  const LandmarkView e = view_of(lm, {-10.0, -0.01});
  EXPECT_NEAR(view_change_rad(d, e), 0.002, 1e-6);
}

// With min_view_change_rad, a second observation of a landmark from (nearly) the same view is a
// hit for it and nothing else: the landmark and the weights stay; once the view changed enough
// the observation updates it again.
TEST(LandmarkDecorrelation, ObservationFromAnUnchangedViewIsAHitWithoutAnUpdate) {
  SlamOptions so;
  so.particles = 5;
  so.odom_noise_trans_per_m = so.odom_noise_rot_per_rad = so.odom_noise_rot_per_m = 0.0;
  so.min_view_change_rad = 0.1;
  FastSlam slam(so);
  LandmarkObservation ob;
  ob.z = {8.0, 2.0, 0.3};
  ob.noise = Eigen::Vector3d(0.01, 0.01, 0.0004).asDiagonal();
  slam.update({ob}, test::empty_scan(0.0));
  Landmark first;
  int count = 0;
  slam.best().landmarks.for_each([&](const LandmarkKey&, const Landmark& lm) {
    first = lm;
    ++count;
  });
  ASSERT_EQ(count, 1);

  LandmarkObservation again = ob;
  again.z = {8.3, 1.8, 0.35};  // within the gate, off the landmark; same view (no motion)
  const SlamUpdate u = slam.update({again}, test::empty_scan(1.0));
  EXPECT_EQ(u.associated, so.particles);
  EXPECT_EQ(u.created, 0);
  EXPECT_EQ(u.best_association, std::vector<int>{first.id});
  for (const Particle& p : slam.particles()) {
    EXPECT_NEAR(p.log_weight, -std::log(5.0), 1e-12);
    p.landmarks.for_each([&](const LandmarkKey&, const Landmark& lm) {
      EXPECT_EQ(lm.mean, first.mean);
      EXPECT_EQ(lm.cov, first.cov);
      EXPECT_EQ(lm.last_seen_s, 1.0);
      EXPECT_EQ(lm.observations, 2);
    });
  }
  // Driven 2 m sideways (view change ~0.24 rad): the observation updates the landmark.
  slam.predict(Pose2(0.0, -2.0, 0.0));
  LandmarkObservation moved = again;
  moved.z = {8.3, 3.8, 0.35};
  slam.update({moved}, test::empty_scan(2.0));
  slam.best().landmarks.for_each([&](const LandmarkKey&, const Landmark& lm) {
    EXPECT_GT((lm.mean.head<2>() - first.mean.head<2>()).norm(), 0.05);
    EXPECT_LT(lm.cov(0, 0), first.cov(0, 0));
  });
  // Off (the default): the same-view observation updates it.
  so.min_view_change_rad = 0.0;
  FastSlam plain(so);
  plain.update({ob}, test::empty_scan(0.0));
  plain.update({again}, test::empty_scan(1.0));
  plain.best().landmarks.for_each([&](const LandmarkKey&, const Landmark& lm) {
    EXPECT_GT((lm.mean.head<2>() - first.mean.head<2>()).norm(), 0.05);
  });
}

}  // namespace
}  // namespace parkmap
