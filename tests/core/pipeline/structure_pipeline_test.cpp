// The structure checks on the recent scans, through the pipeline (issue 19): a bench (4 m x
// 0.4 m) gives a car's L from either side; once the robot has driven round it, the returns of
// its far face from the first pass lie inside the box the second pass hypothesises.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "core/pipeline/pipeline.h"
#include "tests/core/scanmatch/scan_world_helpers.h"

namespace parkmap {
namespace {

// Along y = -3 heading +x from x = 0 to 20, a half circle of radius 3 round (20, 0), back along
// y = +3 heading -x: one pose every 0.2 m.
std::vector<Pose2> drive_round() {
  std::vector<Pose2> path;
  for (double x = 0.0; x < 20.0; x += 0.2) path.emplace_back(x, -3.0, 0.0);
  for (double a = -M_PI / 2; a < M_PI / 2; a += 0.2 / 3.0)
    path.emplace_back(20.0 + 3.0 * std::cos(a), 3.0 * std::sin(a), a + M_PI / 2);
  for (double x = 20.0; x > 0.0; x -= 0.2) path.emplace_back(x, 3.0, M_PI);
  return path;
}

struct BenchRun {
  int accepted_on_bench = 0;  // accepted hypotheses centred within 1.5 m of the bench
  int inside_seen = 0;        // ... rejected because recent scans saw inside them
  int map_vehicles_on_bench = 0;
};

// The drive round the bench is 30 m: the recent scans must reach back that far (the default 30
// scans, one per 0.3 m, do not: over a longer window a drifting odometry misplaces cars' own far
// sides; docs/structure.md).
BenchRun run_past_the_bench(Params p) {
  p.structure.context_scans = 150;
  test::World w;
  w.box(10.0, 0.0, 2.0, 0.2);  // the bench
  Pipeline pipeline(p);
  const std::vector<Pose2> path = drive_round();
  BenchRun r;
  const Eigen::Vector2d bench(10.0, 0.0);
  for (size_t k = 0; k < path.size(); ++k) {
    LaserScan scan = test::cast(w, path[k], 361, M_PI, 30.0, 0.005, static_cast<unsigned>(k + 1));
    scan.t_s = 0.1 * static_cast<double>(k);
    const auto frame = pipeline.step(scan, Odometry{scan.t_s, path[k]});
    const Pose2 sensor = path[k] * scan.sensor_in_robot;
    for (const auto& h : frame->detection->hypotheses) {
      if ((sensor.transform(h.box.pose.translation()) - bench).norm() > 1.5) continue;
      r.accepted_on_bench += h.accepted;
      r.inside_seen += h.reason == RejectReason::kInsideSeen;
    }
  }
  // The map's frame is the first pose's.
  const Eigen::Vector2d bench_in_map = path.front().inverse_transform(bench);
  for (const auto& v : pipeline.build_map().vehicles)
    r.map_vehicles_on_bench += (v.pose.translation() - bench_in_map).norm() < 1.5;
  return r;
}

TEST(StructurePipeline, ABenchSeenFromBothSidesIsRejectedOnceItsFarFaceWasSeen) {
  Params off;
  off.structure.max_points_inside = -1;
  const BenchRun paper = run_past_the_bench(off);
  // Without the check the bench is a vehicle from both passes.
  EXPECT_GT(paper.accepted_on_bench, 5);
  EXPECT_EQ(paper.inside_seen, 0);
  EXPECT_GE(paper.map_vehicles_on_bench, 1);
  const BenchRun checked = run_past_the_bench(Params{});
  EXPECT_GT(checked.inside_seen, 5);
  EXPECT_LT(checked.accepted_on_bench, paper.accepted_on_bench);
}

}  // namespace
}  // namespace parkmap
