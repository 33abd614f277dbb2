// The observation noise follows what the scan showed of the vehicle
// (core/pipeline/vehicle_slam_observation.h).
#include "core/pipeline/vehicle_slam_observation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace parkmap {
namespace {

Segment piece(double ax, double ay, double bx, double by) {
  Segment s;
  s.a = {ax, ay};
  s.b = {bx, by};
  return s;
}

// A 4.5 x 1.8 box 10 m ahead along the sensor's x axis (its axis along x too): the long side
// y = -0.9 (nearest the sensor's right) over 3 m and, optionally, the short side x = +2.25.
VehicleHypothesis hypothesis(double length_m, bool short_side, bool long_side = true) {
  VehicleHypothesis h;
  h.box = {Pose2(10.0, 0.0, 0.0), length_m, 1.8};
  if (long_side) h.filtered_pieces.push_back(piece(8.5, -0.9, 11.5, -0.9));
  if (short_side) {
    const double end = 10.0 + 0.5 * length_m;
    h.filtered_pieces.push_back(piece(end, -0.8, end, 0.7));
  }
  return h;
}

double along_std(const LandmarkObservation& ob, const SlamOptions& o) {
  const double sxy = o.obs_sigma_xy_m + o.obs_sigma_xy_per_m * 10.0;
  return std::sqrt(ob.noise(0, 0) - sxy * sxy);
}

TEST(VehicleSlamObservation, AlongAxisNoiseFollowsTheSeenEnds) {
  SlamOptions o;
  o.obs_sigma_along_m = 0.18;
  o.obs_sigma_along_measured_m = 0.06;
  o.obs_sigma_along_unseen_m = 0.6;
  const VehicleModelOptions model;
  const auto assumed = vehicle_slam_observation(hypothesis(4.5, true), 3, 1.0, o, model);
  const auto measured = vehicle_slam_observation(hypothesis(4.1, true), 3, 1.0, o, model);
  const auto unseen = vehicle_slam_observation(hypothesis(4.5, false), 3, 1.0, o, model);
  EXPECT_NEAR(along_std(assumed, o), o.obs_sigma_along_m, 1e-9);
  EXPECT_NEAR(along_std(measured, o), o.obs_sigma_along_measured_m, 1e-9);
  EXPECT_NEAR(along_std(unseen, o), o.obs_sigma_along_unseen_m, 1e-9);
  // Across the axis (sensor y here) only the isotropic part.
  const double sxy = o.obs_sigma_xy_m + o.obs_sigma_xy_per_m * 10.0;
  EXPECT_NEAR(assumed.noise(1, 1), sxy * sxy, 1e-12);
  EXPECT_NEAR(assumed.noise(0, 1), 0.0, 1e-12);
  EXPECT_EQ(assumed.source, 3);
  EXPECT_EQ(assumed.z, Eigen::Vector3d(10.0, 0.0, 0.0));
}

TEST(VehicleSlamObservation, AxisNoiseIsLargerWithoutALongSide) {
  SlamOptions o;
  const VehicleModelOptions model;
  const auto side = vehicle_slam_observation(hypothesis(4.5, true), 0, 1.0, o, model);
  const auto end = vehicle_slam_observation(hypothesis(4.5, true, false), 0, 1.0, o, model);
  EXPECT_NEAR(std::sqrt(side.noise(2, 2)), o.obs_sigma_theta_rad, 1e-12);
  EXPECT_NEAR(std::sqrt(end.noise(2, 2)), o.obs_sigma_theta_end_only_rad, 1e-12);
  // A rescued hypothesis (4.1) is `scale` times noisier in every std.
  const auto rescued = vehicle_slam_observation(hypothesis(4.5, true), 0, 2.0, o, model);
  EXPECT_NEAR(rescued.noise(2, 2), 4.0 * side.noise(2, 2), 1e-12);
  EXPECT_NEAR(rescued.noise(1, 1), 4.0 * side.noise(1, 1), 1e-12);
}

TEST(VehicleSlamObservation, TheViewClassFollowsTheSeenLengthsAndTheMeasuredLength) {
  VisibleSides seen;
  seen.long_side_m = 1.49;
  seen.short_side_m = 0.5;
  ObservationView v = observation_view(seen);
  EXPECT_FALSE(v.long_side);
  EXPECT_TRUE(v.short_side);
  EXPECT_EQ(v.along, AlongFix::kModelLength);
  seen.long_side_m = 1.5;
  seen.length_measured = true;
  v = observation_view(seen);
  EXPECT_TRUE(v.long_side);
  EXPECT_EQ(v.along, AlongFix::kLengthMeasured);
  seen.short_side_m = 0.49;
  EXPECT_EQ(observation_view(seen).along, AlongFix::kNoShortSide);
}

TEST(VehicleSlamObservation, SaysWhichSidesAnchoredTheCentre) {
  const VehicleModelOptions model;
  const VisibleSides v = visible_sides(hypothesis(4.5, true), model);
  EXPECT_NEAR(v.long_side_m, 3.0, 1e-12);
  EXPECT_NEAR(v.short_side_m, 1.5, 1e-12);
  EXPECT_EQ(v.anchor_x, 1);   // the short side seen is the box's +x end
  EXPECT_EQ(v.anchor_y, -1);  // the long side seen is at -y
  EXPECT_FALSE(v.length_measured);
  EXPECT_TRUE(visible_sides(hypothesis(4.1, true), model).length_measured);
  EXPECT_EQ(visible_sides(hypothesis(4.5, false), model).anchor_x, 0);
  SlamOptions o;
  // The sizes are always passed on (the map's measured size); only use_landmark_size
  // re-centres with them.
  const auto plain = vehicle_slam_observation(hypothesis(4.5, true), 0, 1.0, o, model);
  EXPECT_EQ(plain.anchor_x, 1);
  EXPECT_FALSE(plain.recentre);
  EXPECT_EQ(plain.noise_sized(0, 0), 0.0);
  o.use_landmark_size = true;
  o.obs_sigma_along_measured_m = 0.06;
  const auto ob = vehicle_slam_observation(hypothesis(4.5, true), 0, 1.0, o, model);
  EXPECT_TRUE(ob.recentre);
  EXPECT_EQ(ob.anchor_x, 1);
  EXPECT_EQ(ob.anchor_y, -1);
  EXPECT_DOUBLE_EQ(ob.length_m, 4.5);
  EXPECT_GT(ob.noise_sized(0, 0), 0.0);
  EXPECT_LT(ob.noise_sized(0, 0), ob.noise(0, 0));
}

TEST(VehicleSlamObservation, OnlyASizeMeasuredUpToATrueEndFeedsTheLandmarksSize) {
  // A 5.2 m box whose far end the refinement did not see is a lower bound: the landmark's size
  // must not average it (vehicle_size.h), though the noise still takes it as measured.
  const VehicleModelOptions model;
  const SlamOptions o;
  VehicleHypothesis bound = hypothesis(5.2, true);
  bound.length_to_end = false;
  const auto lower = vehicle_slam_observation(bound, 0, 1.0, o, model);
  EXPECT_FALSE(lower.length_measured);
  EXPECT_EQ(observation_view(visible_sides(bound, model)).along, AlongFix::kLengthMeasured);
  VehicleHypothesis seen = bound;
  seen.length_to_end = true;
  EXPECT_TRUE(vehicle_slam_observation(seen, 0, 1.0, o, model).length_measured);
  // Up to a true end but the model's size exactly: not measured either way.
  VehicleHypothesis model_size = hypothesis(4.5, true);
  model_size.length_to_end = true;
  EXPECT_FALSE(vehicle_slam_observation(model_size, 0, 1.0, o, model).length_measured);
}

}  // namespace
}  // namespace parkmap
