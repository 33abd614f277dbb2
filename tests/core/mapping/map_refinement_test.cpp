// Least-squares refinement of the map and path (core/mapping/map_refinement.h) on a synthetic
// loop with known truth: a drifted path and the map placed from it are pulled back to the truth.
#include "core/mapping/map_refinement.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/angle.h"
#include "tests/core/mapping/refinement_world.h"

namespace parkmap {
namespace {

using namespace parkmap::test;  // NOLINT: the shared synthetic world

// Dead reckoning alone would be tens of metres off after two laps.
constexpr double kBias = 0.003;  // rad per metre: 41 deg over the two laps

TEST(MapRefinement, PullsADriftedPathAndItsMapBackToTheTruth) {
  const World w = make_world(kBias);
  const double before_path = rmse(w.drifted, w.truth), before_map = rmse(w.drifted_cars, w.cars);
  ASSERT_GT(before_path, 0.1);
  ASSERT_GT(before_map, 0.1);
  const MapRefinement r =
      refine_map(shared(w.steps), w.drifted, w.drifted_cars, slam_options(), {});
  EXPECT_EQ(r.steps, static_cast<int>(w.steps.size()));
  EXPECT_EQ(r.associated, r.observations) << "every exact observation finds its car";
  EXPECT_LT(r.cost_after, 0.01 * r.cost_before);
  EXPECT_LT(rmse(r.step_poses, w.truth), 0.05);
  EXPECT_LT(rmse(r.vehicles, w.cars), 0.05);
  EXPECT_LT(worst_axis_error(r.vehicles, w.cars), deg2rad(0.5));
  // The first pose anchors the frame.
  EXPECT_EQ(r.step_poses[0].x, w.drifted[0].x);
  EXPECT_EQ(r.step_poses[0].theta, w.drifted[0].theta);
}

// A 6 m van (car 0) seen only from its +x end, each view with the 4.5 m model length: its
// centres sit 0.75 m towards that end. Given the van's measured length the refinement
// re-centres them (recentred(), refinement_step.h) and places the van at its true centre.
TEST(MapRefinement, ModelLengthViewsAreReCentredWithTheVehiclesMeasuredLength) {
  World w = make_world(kBias);
  const Pose2 sensor_in_robot(0.5, 0.0, 0.0);
  int views = 0;
  for (size_t i = 0; i < w.steps.size(); ++i) {
    const Pose2 sensor = w.truth[i] * sensor_in_robot;
    for (RefinementObservation& ob : w.steps[i].observations) {
      const Pose2 seen = sensor * Pose2(ob.z.x(), ob.z.y(), ob.z.z());
      if ((seen.translation() - w.cars[0].translation()).norm() > 1e-6) continue;
      // The van's +x end (its world axis) is the view's +x or -x end by the view's axis.
      ob.anchor_x = std::cos(seen.theta - w.cars[0].theta) > 0.0 ? 1 : -1;
      ob.length_m = 4.5;
      ob.length_measured = false;
      ob.z.x() += ob.anchor_x * 0.75 * std::cos(ob.z.z());
      ob.z.y() += ob.anchor_x * 0.75 * std::sin(ob.z.z());
      // A model-length view's std along the axis (obs_sigma_along_m): within the gate.
      ob.noise = Eigen::Vector3d(0.25 * 0.25, 0.25 * 0.25, 0.01 * 0.01).asDiagonal();
      ++views;
    }
  }
  ASSERT_GT(views, 5);
  auto error = [&](const std::vector<double>& lengths) {
    const MapRefinement r = refine_map(shared(w.steps), w.drifted, w.drifted_cars, slam_options(),
                                       {}, {}, {}, std::nullopt, {}, lengths);
    EXPECT_EQ(r.associated, r.observations);
    return (r.vehicles[0].translation() - w.cars[0].translation()).norm();
  };
  std::vector<double> lengths(w.cars.size(), 0.0);
  EXPECT_GT(error(lengths), 0.6);  // unknown length: the model's centre
  lengths[0] = 6.0;
  EXPECT_LT(error(lengths), 0.05);
}

TEST(MapRefinement, AnAxisSeenTheOtherWayRoundIsTheSameAxis) {
  World w = make_world(kBias);
  for (RefinementStep& s : w.steps)
    for (RefinementObservation& ob : s.observations) ob.z.z() = normalize_angle(ob.z.z() + kPi);
  for (Pose2& c : w.drifted_cars) c.theta = normalize_angle(c.theta + kPi);
  const MapRefinement r =
      refine_map(shared(w.steps), w.drifted, w.drifted_cars, slam_options(), {});
  EXPECT_LT(rmse(r.step_poses, w.truth), 0.05);
  EXPECT_LT(worst_axis_error(r.vehicles, w.cars), deg2rad(0.5));
  for (const Pose2& v : r.vehicles) {
    EXPECT_GT(v.theta, -kPi / 2 - 1e-12);
    EXPECT_LE(v.theta, kPi / 2 + 1e-12);
  }
}

TEST(MapRefinement, WrongDetectionsAreLeftOutOrDownWeighted) {
  World w = make_world(kBias);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-6.0, 6.0);
  // A phantom beside every tenth step: some far from any car (not associated), some within a
  // metre of one (associated, then down-weighted by the Huber loss).
  for (size_t i = 0; i < w.steps.size(); i += 10) {
    RefinementObservation ob;
    ob.z = {u(rng), u(rng), 0.3};
    ob.noise = Eigen::Vector3d(0.01, 0.01, 1e-4).asDiagonal();
    w.steps[i].observations.push_back(ob);
  }
  const MapRefinement r =
      refine_map(shared(w.steps), w.drifted, w.drifted_cars, slam_options(), {});
  EXPECT_LT(r.associated, r.observations);
  EXPECT_LT(rmse(r.step_poses, w.truth), 0.08);
  EXPECT_LT(rmse(r.vehicles, w.cars), 0.08);
}

TEST(MapRefinement, WorksWithoutOdometryFromTheObservationsAlone) {
  const World w = make_world(kBias, false);
  const MapRefinement r =
      refine_map(shared(w.steps), w.drifted, w.drifted_cars, slam_options(), {});
  EXPECT_LT(rmse(r.step_poses, w.truth), 0.05);
  EXPECT_LT(rmse(r.vehicles, w.cars), 0.05);
}

TEST(MapRefinement, EstimatesTheOdometrysScaleErrorAndHeadingDriftWhenAsked) {
  const World w = make_world(kBias, true, 0.03);
  MappingOptions o;
  o.refine_odometry_calibration = false;
  const MapRefinement off =
      refine_map(shared(w.steps), w.drifted, w.drifted_cars, slam_options(), o);
  EXPECT_EQ(off.odometry_scale_error, 0.0);
  o.refine_odometry_calibration = true;
  const MapRefinement r = refine_map(shared(w.steps), w.drifted, w.drifted_cars, slam_options(), o);
  EXPECT_NEAR(r.odometry_scale_error, 0.03, 0.003);
  EXPECT_NEAR(r.odometry_heading_drift_rad_per_m, kBias, 0.0003);
  EXPECT_NEAR(r.odometry_rotation_scale_error, 0.0, 0.01);
  EXPECT_LT(rmse(r.step_poses, w.truth), 0.05);
  EXPECT_LT(rmse(r.step_poses, w.truth), rmse(off.step_poses, w.truth));
}

TEST(MapRefinement, KeyframesCarryTheStepsBetweenThemAndGiveTheSameMap) {
  // The simulator's heading drift (0.0003 rad/m): over a keyframe's 3 m the odometry that moves
  // the observations is then good to a few centimetres, within the noise it adds.
  const World w = make_world(0.0003);
  MappingOptions o;
  o.refine_keyframe_m = 3.5;  // the steps are 1 m apart: every fourth is a keyframe on straights
  RefinementSteps folded;
  std::vector<Pose2> initial, truth;
  for (size_t i = 0; i < w.steps.size(); ++i) {
    const size_t before = folded.size();
    append_refinement_step(folded, w.steps[i], slam_options(), o);
    if (folded.size() > before) {
      initial.push_back(w.drifted[i]);
      truth.push_back(w.truth[i]);
    }
  }
  size_t observations = 0;
  for (const auto& s : folded) observations += s->observations.size();
  size_t all = 0;
  for (const RefinementStep& s : w.steps) all += s.observations.size();
  EXPECT_EQ(observations, all) << "folding keeps every observation";
  EXPECT_LT(folded.size(), w.steps.size() / 3);
  EXPECT_GT(folded.size(), w.steps.size() / 5);
  const MapRefinement r = refine_map(folded, initial, w.drifted_cars, slam_options(), o);
  EXPECT_LT(rmse(r.step_poses, truth), 0.05);
  EXPECT_LT(rmse(r.vehicles, w.cars), 0.05);
}

TEST(MapRefinement, ZeroPassesLeaveTheInputAsItIs) {
  const World w = make_world(kBias);
  MappingOptions off;
  off.refine_passes = 0;
  const MapRefinement r =
      refine_map(shared(w.steps), w.drifted, w.drifted_cars, slam_options(), off);
  EXPECT_EQ(rmse(r.step_poses, w.drifted), 0.0);
  EXPECT_EQ(rmse(r.vehicles, w.drifted_cars), 0.0);
}

TEST(MapRefinement, WithoutVehiclesThePathIsTheMotionFactorsOwnFromAnyStart) {
  // A rerun after the audit dropped every vehicle starts from the path they bent, without the
  // dead-reckoned start (mapping.refine_from_odometry off): the motion factors are all that is
  // left, and their solution is the one a map that never had vehicles gets.
  const World w = make_world(kBias);
  MappingOptions given_start;
  given_start.refine_from_odometry = false;
  const MapRefinement rerun =
      refine_map(shared(w.steps), w.drifted, {}, slam_options(), given_start);
  const MapRefinement fresh = refine_map(shared(w.steps), w.drifted, {}, slam_options(), {});
  EXPECT_TRUE(rerun.vehicles.empty());
  ASSERT_EQ(rerun.step_poses.size(), fresh.step_poses.size());
  EXPECT_LT(rmse(rerun.step_poses, fresh.step_poses), 1e-6);
  // The filter's drifted path is not it: the odometry has no bias.
  EXPECT_GT(rmse(rerun.step_poses, w.drifted), 0.1);
}

TEST(MapRefinement, WithoutVehiclesThePathIsTheDeadReckonedOne) {
  // Nothing but the odometry links: their least-squares solution is the odometry itself, from
  // the first pose, whatever path the filter gave (issue 19: an exact odometry stays exact).
  const World w = make_world(kBias);
  const MapRefinement r = refine_map(shared(w.steps), w.drifted, {}, slam_options(), {});
  ASSERT_EQ(r.step_poses.size(), w.steps.size());
  EXPECT_TRUE(r.started_from_odometry);
  EXPECT_EQ(r.step_poses[0].x, w.drifted[0].x);
  for (size_t i = 1; i < w.steps.size(); ++i) {
    ASSERT_TRUE(w.steps[i].odometry && w.steps[i - 1].odometry);
    const Pose2 want = w.steps[i - 1].odometry->between(*w.steps[i].odometry);
    const Pose2 got = r.step_poses[i - 1].between(r.step_poses[i]);
    EXPECT_NEAR(got.x, want.x, 1e-9);
    EXPECT_NEAR(got.y, want.y, 1e-9);
    EXPECT_NEAR(got.theta, want.theta, 1e-9);
  }
}

TEST(MapRefinement, StartingFromTheDeadReckonedPathKeepsTheLowerCost) {
  // The filter's path here is the drifted one; the dead-reckoned start reaches the same
  // optimum or a better one, and the kept solution is never worse than the filter start's.
  const World w = make_world(kBias);
  MappingOptions filter_only;
  filter_only.refine_from_odometry = false;
  const MapRefinement a =
      refine_map(shared(w.steps), w.drifted, w.drifted_cars, slam_options(), filter_only);
  const MapRefinement b =
      refine_map(shared(w.steps), w.drifted, w.drifted_cars, slam_options(), {});
  EXPECT_GT(b.cost_from_filter, 0.0);
  EXPECT_GT(b.cost_from_odometry, 0.0);
  EXPECT_EQ(
      b.started_from_odometry,
      b.cost_from_odometry < b.cost_from_filter * (1.0 + MappingOptions{}.refine_start_margin));
  EXPECT_LE(rmse(b.step_poses, w.truth), rmse(a.step_poses, w.truth) + 0.01);
}

}  // namespace
}  // namespace parkmap
