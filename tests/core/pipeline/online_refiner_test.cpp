// OnlineRefiner (core/pipeline/online_refiner.h): solves taken while the pipeline steps on
// (also run under ThreadSanitizer: scripts/test-sanitizers tsan), the last one equal to the
// end-of-run map, and the corrected live path.
#include "core/pipeline/online_refiner.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/geometry/angle.h"
#include "core/mapping/map_eval.h"
#include "core/pipeline/pipeline.h"
#include "core/sim/presets.h"
#include "core/sim/simulator.h"
#include "tests/core/pipeline/short_run.h"

namespace parkmap {
namespace {

SimulatedRun garage(int scans) { return test::short_run("garage", 1, scans); }

SharedPath line_path(int n) {
  SharedPath p;
  for (int i = 0; i < n; ++i) p.push_back({0.1 * i, Pose2(1.0 * i, 0.0, 0.0)});
  return p;
}

TEST(OnlineRefiner, TheLivePathIsTheSolveThenTheMeanPathMovedByItsLastCorrection) {
  OnlineMap online;
  // The solve moved the first three poses 1 m up and turned the last by 90 deg.
  online.trajectory = std::make_shared<const Trajectory>(Trajectory{
      {0.0, Pose2(0.0, 1.0, 0.0)}, {0.1, Pose2(1.0, 1.0, 0.0)}, {0.2, Pose2(2.0, 1.0, kPi / 2)}});
  online.correction = Pose2(2.0, 1.0, kPi / 2) * Pose2(2.0, 0.0, 0.0).inverse();
  const Trajectory t = online_trajectory(online, line_path(5));
  ASSERT_EQ(t.size(), 5u);
  EXPECT_NEAR(t[1].pose.y, 1.0, 1e-12);
  // Scans 3 and 4 were 1 and 2 m ahead along x of scan 2: now along y from (2, 1).
  EXPECT_NEAR(t[3].pose.x, 2.0, 1e-12);
  EXPECT_NEAR(t[3].pose.y, 2.0, 1e-12);
  EXPECT_NEAR(t[4].pose.y, 3.0, 1e-12);
  EXPECT_NEAR(t[4].pose.theta, kPi / 2, 1e-12);
  EXPECT_NEAR(t[4].t_s, 0.4, 1e-12);
  // A solve of more scans than the path has does not apply.
  EXPECT_TRUE(online_trajectory(online, line_path(2)).empty());
}

TEST(OnlineRefiner, SolvesWhileSteppingAndItsLastSolveIsTheEndOfRunMap) {
  const SimulatedRun run = garage(1500);
  Params params;
  Pipeline pipeline(params);
  OnlineRefiner online(20);
  int started = 0;
  int64_t last_scans = 0;
  for (size_t i = 0; i + 1 < run.records.size(); ++i) {
    pipeline.step(run.records[i].scan, run.records[i].odometry);
    if (online.offer(pipeline)) ++started;
    if (auto m = online.latest()) {
      // Each solve covers the scans stepped when it started: later ones more.
      EXPECT_GE(m->scans, last_scans);
      EXPECT_EQ(m->trajectory->size(), static_cast<size_t>(m->scans));
      last_scans = m->scans;
    }
  }
  online.wait();
  if (online.offer(pipeline, true)) ++started;
  online.wait();
  // Asked now, one more scan is reason enough for a solve, with or without an update step in it:
  // the last solve must reach the log's last scan.
  pipeline.step(run.records.back().scan, run.records.back().odometry);
  ASSERT_TRUE(online.offer(pipeline, true));
  ++started;
  online.wait();
  EXPECT_GE(started, 4);
  const auto last = online.latest();
  ASSERT_TRUE(last);
  EXPECT_EQ(last->number, started);
  EXPECT_EQ(last->scans, pipeline.scans());
  ASSERT_TRUE(last->grid);
  ASSERT_TRUE(last->loop_closures);
  const VehicleMap final_map = pipeline.build_map();
  ASSERT_EQ(last->map->vehicles.size(), final_map.vehicles.size());
  for (size_t j = 0; j < final_map.vehicles.size(); ++j) {
    EXPECT_EQ(last->map->vehicles[j].pose.x, final_map.vehicles[j].pose.x);
    EXPECT_EQ(last->map->vehicles[j].pose.y, final_map.vehicles[j].pose.y);
  }
  ASSERT_EQ(last->trajectory->size(), final_map.trajectory.size());
  EXPECT_EQ(last->trajectory->back().pose.x, final_map.trajectory.back().pose.x);
  // Nothing new to solve: no start even when asked.
  EXPECT_FALSE(online.offer(pipeline, true));
  online.reset(20);
  EXPECT_FALSE(online.latest());
  // After a reset the solves count from 1 again.
  EXPECT_TRUE(online.offer(pipeline, true));
  online.wait();
  ASSERT_TRUE(online.latest());
  EXPECT_EQ(online.latest()->number, 1);
}

// Once the lap closes, the live path (the last solve, then the filter's path moved by its
// correction) is nearer the truth than the filter's own mean path.
TEST(OnlineRefiner, AfterTheLoopTheLivePathBeatsTheFiltersMeanPath) {
  const SimulatedRun run = simulate(preset_layout("garage"), SimOptions{}, 1);
  Params params;
  params.slam.motion = 0;  // the paper's odometry motion: the filter alone drifts on this lap
  Pipeline pipeline(params);
  OnlineRefiner online(40);
  for (const ScanRecord& rec : run.records) {
    pipeline.step(rec.scan, rec.odometry);
    // Each solve waited for, so that they are taken every 40 steps whatever the machine's
    // speed (the threaded use is the test above).
    if (online.offer(pipeline)) online.wait();
  }
  const auto last = online.latest();
  ASSERT_TRUE(last);
  EXPECT_LT(last->scans, pipeline.scans()) << "the last solve should be one taken on the way";
  const Trajectory live = online_trajectory(*last, pipeline.mean_trajectory());
  ASSERT_EQ(live.size(), static_cast<size_t>(pipeline.scans()));
  const double live_m = evaluate_trajectory(live, run.truth.trajectory).rmse_m;
  const double mean_m =
      evaluate_trajectory(pipeline.mean_trajectory().to_trajectory(), run.truth.trajectory).rmse_m;
  SCOPED_TRACE("live " + std::to_string(live_m) + " m, filter mean " + std::to_string(mean_m) +
               " m, solve at scan " + std::to_string(last->scans));
  EXPECT_LT(live_m, 0.20);
  EXPECT_LT(live_m, 0.7 * mean_m);
  // Issue 18: the live map near the end within 0.05 m of the final one (the vehicles of both).
  const VehicleMap final_map = pipeline.build_map();
  double sum = 0.0, worst = 0.0;
  int both = 0;
  for (const MapVehicle& v : last->map->vehicles) {
    double nearest = 1e9;
    for (const MapVehicle& w : final_map.vehicles)
      nearest = std::min(nearest, (v.pose.translation() - w.pose.translation()).norm());
    if (nearest > 1.0) continue;
    sum += nearest;
    worst = std::max(worst, nearest);
    ++both;
  }
  ASSERT_GT(both, 0);
  RecordProperty("live_to_final_mean_m", std::to_string(sum / both));
  RecordProperty("live_to_final_max_m", std::to_string(worst));
  EXPECT_LE(sum / both, 0.05);
  EXPECT_GE(both, static_cast<int>(0.9 * static_cast<double>(final_map.vehicles.size())));
}

TEST(OnlineRefiner, NeverSolvesWhenOffOrWithoutTheRefinement) {
  const SimulatedRun run = garage(300);
  Params off;
  off.mapping.refine_passes = 0;
  Pipeline a(off), b{Params{}};
  OnlineRefiner never(0), no_refinement(1);
  for (const ScanRecord& rec : run.records) {
    a.step(rec.scan, rec.odometry);
    b.step(rec.scan, rec.odometry);
    EXPECT_FALSE(never.offer(b, true));
    EXPECT_FALSE(no_refinement.offer(a, true));
  }
  EXPECT_FALSE(never.latest());
  EXPECT_FALSE(no_refinement.latest());
}

}  // namespace
}  // namespace parkmap
