// Vehicles confirmed between update steps (mapping.confirmations_per_observation, core/mapping/
// confirmations.h), through the pipeline: a car that the filter observes at one update step
// only, and the detector accepts in the 20 scans after it, enters the map with the
// confirmations and stays out without them (the paper's count of observations).
#include <gtest/gtest.h>

#include <vector>

#include "core/pipeline/pipeline.h"
#include "tests/core/scanmatch/scan_world_helpers.h"

namespace parkmap {
namespace {

// The map vehicles after driving 4 m along y = 0 past a 4.5 m x 1.8 m car at (8, -4) (its rear
// end and its near side face the robot all the way), one scan per 0.2 m, with updates so far
// apart that only the first scan updates the filter.
std::vector<MapVehicle> drive_past_one_car(int confirmations_per_observation) {
  Params p;
  p.slam.update_distance_m = 100.0;
  p.mapping.refine_passes = 0;
  p.mapping.confirmations_per_observation = confirmations_per_observation;
  test::World w;
  w.box(8.0, -4.0, 2.25, 0.9);
  Pipeline pipeline(p);
  for (int k = 0; k <= 20; ++k) {
    const Pose2 pose(0.2 * k, 0.0, 0.0);
    LaserScan scan = test::cast(w, pose, 361, M_PI, 30.0, 0.005, static_cast<unsigned>(k + 1));
    scan.t_s = 0.1 * k;
    pipeline.step(scan, Odometry{scan.t_s, pose});
  }
  return pipeline.build_map().vehicles;
}

TEST(PipelineConfirmations, ACarSeenAtOneUpdateStepEntersTheMapByTheScansBetween) {
  const auto confirmed = drive_past_one_car(4);
  ASSERT_EQ(confirmed.size(), 1u);
  EXPECT_NEAR(confirmed[0].pose.x, 8.0, 0.3);
  EXPECT_NEAR(confirmed[0].pose.y, -4.0, 0.3);
  EXPECT_EQ(confirmed[0].observations, 1);  // the filter's own count
  // 20 confirmations are not 21 observations' worth at 21 per observation.
  EXPECT_TRUE(drive_past_one_car(21).empty());
  // The paper's count: one observation, fewer than mapping.min_observations (2).
  EXPECT_TRUE(drive_past_one_car(0).empty());
}

}  // namespace
}  // namespace parkmap
