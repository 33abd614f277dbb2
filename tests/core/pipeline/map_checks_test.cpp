#include "core/pipeline/map_checks.h"

#include <gtest/gtest.h>

#include "core/scanmatch/scan_points.h"

#include "tests/core/mapping/refinement_world.h"

namespace parkmap {
namespace {

VehicleMap map_of(const std::vector<Pose2>& poses, int64_t scans) {
  VehicleMap map;
  for (size_t j = 0; j < poses.size(); ++j) {
    MapVehicle v;
    v.id = static_cast<int>(j);
    v.pose = poses[j];
    map.vehicles.push_back(v);
  }
  for (int64_t k = 0; k <= scans; ++k)
    map.trajectory.push_back({0.1 * static_cast<double>(k), Pose2()});
  return map;
}

// The returns of car 0's face towards the aisle (y = 1.75 m, x 2.1-3.9 m; the car at (3, 4) with
// its axis along y) within 12 m of each step's sensor on the aisle's side (y < 1 m: the face is
// hidden from elsewhere), robot frame: what the audit sees.
RefinementSteps with_front_face(const test::World& w) {
  RefinementSteps out;
  for (size_t i = 0; i < w.steps.size(); ++i) {
    auto points = std::make_shared<ScanPoints>();
    const Pose2 sensor = w.truth[i] * w.steps[i].sensor_in_robot;
    for (double x = 2.1; x <= 3.9; x += 0.1)
      if (sensor.y < 1.0 && (sensor.translation() - Eigen::Vector2d(x, 1.75)).norm() < 12.0)
        points->matched.push_back(w.truth[i].inverse_transform(Eigen::Vector2d(x, 1.75)));
    RefinementStep s = w.steps[i];
    s.scan_points = points;
    out.push_back(std::make_shared<const RefinementStep>(s));
  }
  return out;
}

TEST(MapChecks, TheRefinementAfterTheRebuildStartsFromTheRefinedPathAlone) {
  // Two laps round a block of cars with a 0.003 rad/m heading bias. The map also holds a
  // phantom vehicle no observation lands on, so the rebuild drops it and the refinement runs
  // again, with the dead-reckoned start's margin at its widest (refine_start_margin 1).
  const test::World w = test::make_world(0.003);
  const RefinementSteps steps = test::shared(w.steps);
  Params params;
  params.slam = test::slam_options();
  params.mapping.refine_start_margin = 1.0;
  std::vector<Pose2> initial = w.drifted_cars;
  initial.push_back(Pose2(20.0, 10.0, 0.0));  // inside the block: seen by no step
  VehicleMap map = map_of(initial, steps.back()->scan);
  MapRefinement r = refine_map(steps, w.drifted, initial, params.slam, params.mapping, {},
                               params.loop, std::nullopt, {});
  std::vector<Pose2> start = w.drifted;
  rebuild_from_path(steps, params, {}, {}, map, r, start, initial);
  EXPECT_EQ(r.rebuild_dropped, 1);
  EXPECT_TRUE(r.rebuilt);
  // Run again from the refined path and the rebuilt vehicles only.
  EXPECT_FALSE(r.started_from_odometry);
  EXPECT_FALSE(rerun_options(params, r).refine_from_odometry);
  ASSERT_EQ(map.vehicles.size(), w.cars.size());
  EXPECT_LT(test::rmse(r.step_poses, w.truth), 0.05);
  EXPECT_LT(test::rmse(r.vehicles, w.cars), 0.05);
}

TEST(MapChecks, WhatTheAuditDropsBeforeTheRebuildTheRebuildLandsWhereTheCarIs) {
  // The path refined and right, but car 0 (at (3, 4), its axis along y) held by a box 1.5 m
  // towards the aisle: the car's face towards the aisle lies in the box's core.
  const test::World w = test::make_world(0.0);
  const RefinementSteps steps = with_front_face(w);
  Params params;
  params.slam = test::slam_options();
  // That face is all the world returns: nothing beside the car, which the flanks test would
  // take for a car walled in (map_audit_test.cpp has that test).
  params.structure.map_min_free_flanks = 0;
  std::vector<Pose2> vehicles = w.cars;
  vehicles[0] = Pose2(3.0, 2.5, w.cars[0].theta);
  VehicleMap map = map_of(vehicles, steps.back()->scan);
  MapRefinement r;
  r.step_poses = w.truth;
  r.vehicles = vehicles;
  std::vector<Pose2> start = w.truth, initial = vehicles;
  ASSERT_EQ(drop_audited(steps, params, initial, map, r), 1);
  ASSERT_EQ(map.vehicles.size(), w.cars.size() - 1);
  EXPECT_EQ(map.vehicles[0].id, 1);  // the map, its poses and the start alike lost the box
  EXPECT_EQ(r.vehicles.size(), map.vehicles.size());
  EXPECT_EQ(initial.size(), map.vehicles.size());
  EXPECT_EQ(r.vehicles[0].x, w.cars[1].x);
  EXPECT_EQ(r.audited, static_cast<int>(w.cars.size()));
  EXPECT_EQ(r.audit_dropped, 1);
  // Car 0's observations now land on no vehicle: the rebuild makes it from them, and the
  // refinement runs again with it. The audit's counts are kept across that refinement.
  rebuild_from_path(steps, params, {}, {}, map, r, start, initial, true);
  EXPECT_EQ(r.rebuild_added, 1);
  EXPECT_EQ(r.rebuild_dropped, 0);
  EXPECT_EQ(r.audit_dropped, 1);
  ASSERT_EQ(map.vehicles.size(), w.cars.size());
  EXPECT_LT((r.vehicles.back().translation() - w.cars[0].translation()).norm(), 0.05);
  // The car itself passes the audit: its face is outside its core.
  EXPECT_EQ(drop_audited(steps, params, initial, map, r), 0);
  EXPECT_EQ(r.audit_dropped, 1);
}

TEST(MapChecks, TheRebuildRefinesAgainWhenTheMapLostVehiclesBeforeItEvenIfItChangesNothing) {
  const test::World w = test::make_world(0.0);
  const RefinementSteps steps = test::shared(w.steps);
  Params params;
  params.slam = test::slam_options();
  VehicleMap map = map_of(w.cars, steps.back()->scan);
  MapRefinement r;
  r.step_poses = w.truth;
  r.vehicles = w.cars;
  std::vector<Pose2> start = w.truth, initial = w.cars;
  rebuild_from_path(steps, params, {}, {}, map, r, start, initial, false);
  EXPECT_FALSE(r.rebuilt);  // every car supported, nothing new: nothing to refine
  rebuild_from_path(steps, params, {}, {}, map, r, start, initial, true);
  EXPECT_TRUE(r.rebuilt);
  EXPECT_EQ(r.rebuild_added + r.rebuild_dropped, 0);
  EXPECT_LT(test::rmse(r.vehicles, w.cars), 0.05);
}

TEST(MapChecks, OnlyARebuiltRefinementIsRunAgainWithoutTheDeadReckonedStart) {
  Params params;
  MapRefinement r;
  EXPECT_TRUE(rerun_options(params, r).refine_from_odometry);
  r.rebuilt = true;
  const MappingOptions o = rerun_options(params, r);
  EXPECT_FALSE(o.refine_from_odometry);
  EXPECT_EQ(o.refine_passes, params.mapping.refine_passes);
  params.mapping.refine_from_odometry = false;
  r.rebuilt = false;
  EXPECT_FALSE(rerun_options(params, r).refine_from_odometry);
}

}  // namespace
}  // namespace parkmap
