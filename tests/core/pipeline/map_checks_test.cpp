#include "core/pipeline/map_checks.h"

#include <gtest/gtest.h>

#include "tests/core/mapping/refinement_world.h"

namespace parkmap {
namespace {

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
  VehicleMap map;
  for (size_t j = 0; j < initial.size(); ++j) {
    MapVehicle v;
    v.id = static_cast<int>(j);
    v.pose = initial[j];
    map.vehicles.push_back(v);
  }
  for (int64_t k = 0; k <= steps.back()->scan; ++k)
    map.trajectory.push_back({0.1 * static_cast<double>(k), Pose2()});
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
