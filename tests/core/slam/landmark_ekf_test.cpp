#include "core/slam/landmark_ekf.h"

#include <gtest/gtest.h>

#include "core/slam/landmark_model.h"

namespace parkmap {
namespace {

Landmark vehicle_at(double x, double y, double theta, const Eigen::Vector3d& var) {
  Landmark lm;
  lm.mean = {x, y, theta};
  lm.cov = var.asDiagonal();
  return lm;
}

LandmarkObservation observe(double x, double y, double theta, const Eigen::Vector3d& var) {
  LandmarkObservation o;
  o.z = {x, y, theta};
  o.noise = var.asDiagonal();
  return o;
}

TEST(LandmarkEkf, VehicleUpdateMatchesTheScalarKalmanAnswer) {
  // Sensor at (2, 1) facing +y; the landmark 3 m ahead of it. H is a rotation, so with an
  // isotropic position noise each world axis is an independent scalar Kalman filter.
  const Pose2 sensor(2.0, 1.0, kPi / 2);
  Landmark lm = vehicle_at(2.0, 4.0, 0.2, {0.04, 0.09, 0.01});
  const Eigen::Vector3d zhat = VehicleLandmarkModel::predict(sensor, lm.mean);
  EXPECT_NEAR(zhat.x(), 3.0, 1e-12);
  EXPECT_NEAR(zhat.y(), 0.0, 1e-12);
  EXPECT_NEAR(zhat.z(), 0.2 - kPi / 2, 1e-12);
  // Seen 0.1 farther and 0.2 to the left: world offset (-0.2, +0.1); axis +0.05.
  const auto o = observe(3.1, 0.2, 0.2 - kPi / 2 + 0.05, {0.01, 0.01, 0.0025});
  const auto in = innovation<VehicleLandmarkModel>(lm, sensor, o);
  // d2 = 0.1^2/0.1 + 0.2^2/0.05 + 0.05^2/0.0125 in the sensor frame (S = diag(.1, .05, .0125))
  EXPECT_NEAR(in.mahalanobis2, 0.01 / 0.10 + 0.04 / 0.05 + 0.0025 / 0.0125, 1e-9);
  const double log_det = std::log(0.10 * 0.05 * 0.0125);
  EXPECT_NEAR(in.log_likelihood, -0.5 * in.mahalanobis2 - 0.5 * (3 * std::log(2 * kPi) + log_det),
              1e-9);
  ekf_update<VehicleLandmarkModel>(lm, o, in);
  EXPECT_NEAR(lm.mean.x(), 2.0 + 0.8 * -0.2, 1e-9);  // K = 0.04 / 0.05
  EXPECT_NEAR(lm.mean.y(), 4.0 + 0.9 * 0.1, 1e-9);   // K = 0.09 / 0.10
  EXPECT_NEAR(lm.mean.z(), 0.2 + 0.8 * 0.05, 1e-9);  // K = 0.01 / 0.0125
  EXPECT_NEAR(lm.cov(0, 0), 0.2 * 0.04, 1e-12);
  EXPECT_NEAR(lm.cov(1, 1), 0.1 * 0.09, 1e-12);
  EXPECT_NEAR(lm.cov(2, 2), 0.2 * 0.01, 1e-12);
  EXPECT_NEAR(lm.cov(0, 1), 0.0, 1e-12);
}

TEST(LandmarkEkf, AxisIsAveragedModuloPi) {
  // A landmark at 89 deg seen at -89 deg (= 91 deg): the axes differ by 2 deg, not 178.
  const Pose2 sensor;
  const double v = 0.01;
  Landmark lm = vehicle_at(5.0, 0.0, deg2rad(89.0), {v, v, v});
  const auto o = observe(5.0, 0.0, deg2rad(-89.0), {v, v, v});
  const auto in = innovation<VehicleLandmarkModel>(lm, sensor, o);
  EXPECT_NEAR(in.nu.z(), deg2rad(2.0), 1e-12);
  EXPECT_NEAR(in.mahalanobis2, deg2rad(2.0) * deg2rad(2.0) / (2 * v), 1e-12);
  ekf_update<VehicleLandmarkModel>(lm, o, in);
  EXPECT_NEAR(lm.mean.z(), kPi / 2, 1e-9);  // 90 deg, stored in (-pi/2, pi/2]
  EXPECT_NEAR(lm.cov(2, 2), v / 2, 1e-12);
}

TEST(LandmarkEkf, NewLandmarkInvertsTheObservationAndRotatesItsNoise) {
  const Pose2 sensor(1.0, 1.0, kPi / 2);
  const auto o = observe(2.0, 0.0, 0.0, {0.04, 0.01, 0.0025});  // 2 m ahead, axis along the view
  const Landmark lm = new_landmark<VehicleLandmarkModel>(sensor, o, 7, 12.5);
  EXPECT_EQ(lm.id, 7);
  EXPECT_EQ(lm.dim, 3);
  EXPECT_NEAR(lm.mean.x(), 1.0, 1e-12);
  EXPECT_NEAR(lm.mean.y(), 3.0, 1e-12);
  EXPECT_NEAR(lm.mean.z(), kPi / 2, 1e-12);
  // The range noise (sensor x) lies along world y now.
  EXPECT_NEAR(lm.cov(0, 0), 0.01, 1e-12);
  EXPECT_NEAR(lm.cov(1, 1), 0.04, 1e-12);
  EXPECT_NEAR(lm.cov(2, 2), 0.0025, 1e-12);
  EXPECT_EQ(lm.observations, 1);
  EXPECT_DOUBLE_EQ(lm.first_seen_s, 12.5);
  // Seen again exactly as predicted: innovation zero, likelihood the peak of N(0, 2R).
  const auto in = innovation<VehicleLandmarkModel>(lm, sensor, o);
  EXPECT_NEAR(in.mahalanobis2, 0.0, 1e-18);
  // p0 equals the density of an innovation on the gate with S = 2R.
  EXPECT_NEAR(new_landmark_log_likelihood<VehicleLandmarkModel>(o, 9.0), in.log_likelihood - 4.5,
              1e-9);
}

TEST(LandmarkEkf, PointLandmarksUseTheSameFilter) {
  const Pose2 sensor(0.0, 0.0, kPi);  // facing -x
  LandmarkObservation o;
  o.z = {4.0, 0.0, 0.0};
  o.noise = Eigen::Vector3d(0.01, 0.01, 1.0).asDiagonal();
  Landmark lm = new_landmark<PointLandmarkModel>(sensor, o, 1, 0.0);
  EXPECT_EQ(lm.dim, 2);
  EXPECT_NEAR(lm.mean.x(), -4.0, 1e-12);
  EXPECT_NEAR(lm.mean.y(), 0.0, 1e-12);
  o.z = {4.0, 0.1, 0.0};  // 0.1 to the sensor's left = world -y
  const auto in = innovation<PointLandmarkModel>(lm, sensor, o);
  EXPECT_NEAR(in.mahalanobis2, 0.01 / 0.02, 1e-12);
  ekf_update<PointLandmarkModel>(lm, o, in);
  EXPECT_NEAR(lm.mean.y(), -0.05, 1e-12);
  EXPECT_NEAR(lm.cov(1, 1), 0.005, 1e-12);
  EXPECT_DOUBLE_EQ(lm.cov(2, 2), 0.0);  // the unused axis stays untouched
}

}  // namespace
}  // namespace parkmap
