// The observation model checked against truth (core/pipeline/observation_noise.h): known
// offsets of a hypothesis from its truth vehicle land in the right group with the right error,
// beside the std vehicle_slam_observation() gives them.
#include "core/pipeline/observation_noise.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/pipeline/vehicle_slam_observation.h"

namespace parkmap {
namespace {

// A 4.5 x 1.8 box near (10, 0) with its axis along x: optionally a 3 m long side at y = -0.9
// and the short side at the +x end (pieces in the sensor frame, like the detector's).
VehicleHypothesis hypothesis(const Pose2& pose, bool long_side, bool short_side) {
  VehicleHypothesis h;
  h.box = {pose, 4.5, 1.8};
  if (long_side) h.filtered_pieces.push_back(Segment{{8.5, -0.9}, {11.5, -0.9}});
  if (short_side) h.filtered_pieces.push_back(Segment{{12.25, -0.8}, {12.25, 0.7}});
  return h;
}

TEST(ObservationNoise, ErrorsGoToTheGroupsOfTheModelInTheTruthVehiclesFrame) {
  const SlamOptions slam;
  const VehicleModelOptions vehicle;
  const OrientedBox truth{Pose2(10.0, 0.0, 0.0), 4.5, 1.8};
  ObservationNoise noise;
  // 5 cm across, 20 cm along, 0.01 rad off; both sides seen, model length.
  add_observation_error(hypothesis(Pose2(10.2, 0.05, 0.01), true, true), truth, slam, vehicle,
                        noise);
  EXPECT_EQ(noise[NoiseKind::kAxisLongSide].n, 1);
  EXPECT_EQ(noise[NoiseKind::kAxisEndOnly].n, 0);
  EXPECT_NEAR(noise[NoiseKind::kAxisLongSide].rms_error(), 0.01, 1e-12);
  EXPECT_NEAR(noise[NoiseKind::kAxisLongSide].model_rms_std(), slam.obs_sigma_theta_rad, 1e-12);
  EXPECT_NEAR(noise[NoiseKind::kAcross].rms_error(), 0.05, 1e-12);
  EXPECT_EQ(noise[NoiseKind::kAlongModel].n, 1);
  EXPECT_NEAR(noise[NoiseKind::kAlongModel].rms_error(), 0.2, 1e-12);
  // The model: isotropic sxy (growing with the range) plus obs_sigma_along_m along the axis.
  const auto ob = vehicle_slam_observation(hypothesis(Pose2(10.2, 0.05, 0.01), true, true), 0, 1.0,
                                           slam, vehicle);
  const double sxy = slam.obs_sigma_xy_m + slam.obs_sigma_xy_per_m * std::hypot(10.2, 0.05);
  EXPECT_NEAR(noise[NoiseKind::kAcross].model_rms_std(), sxy, 1e-3);
  EXPECT_NEAR(noise[NoiseKind::kAlongModel].model_rms_std(),
              std::hypot(sxy, slam.obs_sigma_along_m), 1e-3);
  EXPECT_NEAR(ob.noise(2, 2), std::pow(slam.obs_sigma_theta_rad, 2), 1e-15);
}

TEST(ObservationNoise, TheTruthFrameNotTheSensorsDecidesAlongAndAcross) {
  const SlamOptions slam;
  const VehicleModelOptions vehicle;
  // The same geometry turned by 90 deg about the sensor: the vehicle's axis is the sensor's y,
  // so a sensor-x offset is across the vehicle.
  const Pose2 turn(0.0, 0.0, kPi / 2);
  VehicleHypothesis h = hypothesis(Pose2(10.0, 0.0, 0.0), true, true);
  for (Segment& s : h.filtered_pieces) {
    s.a = turn.transform(s.a);
    s.b = turn.transform(s.b);
  }
  h.box.pose = Pose2(-0.07, 10.0, kPi / 2);  // 7 cm across (towards -x)
  ObservationNoise noise;
  add_observation_error(h, {turn * Pose2(10.0, 0.0, 0.0), 4.5, 1.8}, slam, vehicle, noise);
  EXPECT_NEAR(noise[NoiseKind::kAcross].rms_error(), 0.07, 1e-9);
  EXPECT_NEAR(noise[NoiseKind::kAlongModel].rms_error(), 0.0, 1e-9);
}

TEST(ObservationNoise, ViewsWithoutALongOrAShortSideAreTheirOwnGroups) {
  SlamOptions slam;
  slam.obs_sigma_along_unseen_m = 0.6;
  const VehicleModelOptions vehicle;
  const OrientedBox truth{Pose2(10.0, 0.0, 0.0), 4.5, 1.8};
  ObservationNoise noise;
  add_observation_error(hypothesis(Pose2(10.0, 0.0, 0.03), false, true), truth, slam, vehicle,
                        noise);
  add_observation_error(hypothesis(Pose2(10.0, 0.0, -0.01), false, true), truth, slam, vehicle,
                        noise);
  add_observation_error(hypothesis(Pose2(10.4, 0.0, 0.0), true, false), truth, slam, vehicle,
                        noise);
  EXPECT_EQ(noise[NoiseKind::kAxisEndOnly].n, 2);
  EXPECT_NEAR(noise[NoiseKind::kAxisEndOnly].rms_error(),
              std::sqrt((0.03 * 0.03 + 0.01 * 0.01) / 2), 1e-12);
  EXPECT_NEAR(noise[NoiseKind::kAxisEndOnly].model_rms_std(), slam.obs_sigma_theta_end_only_rad,
              1e-12);
  EXPECT_EQ(noise[NoiseKind::kAlongUnseen].n, 1);
  EXPECT_NEAR(noise[NoiseKind::kAlongUnseen].rms_error(), 0.4, 1e-12);
  EXPECT_GT(noise[NoiseKind::kAlongUnseen].model_rms_std(), 0.6);
  EXPECT_EQ(noise[NoiseKind::kAcross].n, 3);
  // Empty groups report zeros, not NaN.
  EXPECT_EQ(noise[NoiseKind::kAlongMeasured].n, 0);
  EXPECT_EQ(noise[NoiseKind::kAlongMeasured].rms_error(), 0.0);
  EXPECT_EQ(noise[NoiseKind::kAlongMeasured].model_rms_std(), 0.0);
  EXPECT_STREQ(to_string(NoiseKind::kAxisEndOnly), "axis_end_only");
  EXPECT_STREQ(model_parameter(NoiseKind::kAxisEndOnly), "slam.obs_sigma_theta_end_only_rad");
}

}  // namespace
}  // namespace parkmap
