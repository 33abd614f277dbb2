// The laser-only constant-velocity filter: it learns a path's velocity from pose measurements,
// predicts along it (straight and turning), keeps the prediction along a measurement's
// unconstrained direction, damps a single bad measurement and, with a gate, refuses an outlier.
#include "core/scanmatch/velocity_filter.h"

#include <gtest/gtest.h>

#include <cmath>

namespace parkmap {
namespace {

constexpr double kDt = 1.0 / 75.0;  // a SICK LMS's scan period
constexpr int kScans = 75;          // one second tracked

// A path at 2 m/s forward turning at `yaw_rate` rad/s, from the origin.
Pose2 path_at(double t, double yaw_rate) {
  if (std::abs(yaw_rate) < 1e-12) return {2.0 * t, 0.0, 0.0};
  const double r = 2.0 / yaw_rate, th = yaw_rate * t;
  return {r * std::sin(th), r * (1.0 - std::cos(th)), th};
}

Eigen::Matrix3d iso(double sigma_m, double sigma_rad) {
  return Eigen::Vector3d(sigma_m * sigma_m, sigma_m * sigma_m, sigma_rad * sigma_rad).asDiagonal();
}

// The filter after `n` exact-ish measurements of the path (one every kDt).
VelocityFilter tracked(int n, double yaw_rate, const VelocityFilterNoise& noise = {}) {
  VelocityFilter f(noise);
  f.reset(path_at(0.0, yaw_rate));
  for (int k = 1; k <= n; ++k) {
    f.predict(kDt);
    EXPECT_TRUE(f.update(path_at(k * kDt, yaw_rate), iso(0.005, 0.001)));
  }
  return f;
}

TEST(VelocityFilter, LearnsTheVelocityAndPredictsAlongIt) {
  VelocityFilter f = tracked(kScans, 0.0);
  EXPECT_NEAR(f.velocity().x(), 2.0, 0.01);
  EXPECT_NEAR(f.velocity().y(), 0.0, 0.01);
  EXPECT_NEAR(f.velocity().z(), 0.0, 0.005);
  // No measurement for 0.4 s (rejected matches): the path goes on, not held still.
  for (int k = 0; k < 30; ++k) f.predict(kDt);
  EXPECT_NEAR(f.pose().x, path_at((kScans + 30) * kDt, 0.0).x, 0.02);
  EXPECT_NEAR(f.pose().y, 0.0, 0.01);
}

TEST(VelocityFilter, PredictsATurnAtItsYawRate) {
  const double w = 0.4;  // rad/s: 23 deg/s, a car in a corner
  VelocityFilter f = tracked(kScans, w);
  EXPECT_NEAR(f.velocity().z(), w, 0.01);
  for (int k = 0; k < 30; ++k) f.predict(kDt);
  const Pose2 truth = path_at((kScans + 30) * kDt, w);
  EXPECT_NEAR(f.pose().theta, truth.theta, 0.01);
  EXPECT_LT((f.pose().translation() - truth.translation()).norm(), 0.03);
  // The uncertainty grew while predicting: the pose's and the velocity's.
  EXPECT_GT(f.pose_covariance()(1, 1), 1e-5);
}

TEST(VelocityFilter, KeepsThePredictionAlongAnUnconstrainedDirection) {
  VelocityFilter f = tracked(kScans, 0.0);
  const Pose2 predicted = f.predict(kDt);
  // A corridor along x: the match is 0.3 m off along it, free there (the search window's
  // variance), exact across it.
  Eigen::Matrix3d cov = Eigen::Vector3d(0.25, 1e-6, 1e-6).asDiagonal();
  ASSERT_TRUE(f.update(Pose2(predicted.x + 0.3, predicted.y + 0.02, 0.0), cov));
  EXPECT_NEAR(f.pose().x, predicted.x, 0.01);
  EXPECT_NEAR(f.pose().y, predicted.y + 0.02, 0.002);
  EXPECT_NEAR(f.velocity().x(), 2.0, 0.05);
}

TEST(VelocityFilter, DampsOneBadMatchAndGatesAnOutlier) {
  VelocityFilter f = tracked(kScans, 0.0);
  const Pose2 predicted = f.predict(kDt);
  // 0.1 m off with a claimed 1 cm: a car does not move 0.1 m more in one scan period; the
  // prediction, after a second of consistent matches, is the better estimate.
  ASSERT_TRUE(f.update(Pose2(predicted.x + 0.1, 0.0, 0.0), iso(0.01, 0.001)));
  EXPECT_GT(f.pose().x, predicted.x);
  EXPECT_LT(f.pose().x, predicted.x + 0.05);

  VelocityFilterNoise gated;
  gated.gate_chi2 = 16.0;
  VelocityFilter g = tracked(kScans, 0.0, gated);
  const Pose2 p = g.predict(kDt);
  EXPECT_FALSE(g.update(Pose2(p.x + 1.0, 0.0, 0.0), iso(0.01, 0.001)));
  EXPECT_EQ(g.pose().x, p.x);
}

TEST(VelocityFilter, ResetForgetsTheVelocity) {
  VelocityFilter f = tracked(10, 0.0);
  f.reset(Pose2(5.0, 1.0, 0.3));
  EXPECT_EQ(f.velocity(), Eigen::Vector3d::Zero());
  EXPECT_EQ(f.predict(1.0).x, 5.0);
  EXPECT_GT(f.velocity_covariance()(0, 0), 1.0);
}

}  // namespace
}  // namespace parkmap
