// Laser odometry per scan (issue 17: <= 0.3 ms median at 361 beams on one core): one
// LaserOdometry::add_scan = point extraction, correlative search over +-0.5 m / +-15 deg,
// point-to-line refinement, and the insertion into both submap grids. The drive: laps of the
// ray-cast car park of tests/core/scanmatch/scan_world_helpers.h (60 x 30 m, two rows of cars,
// pillars), 0.3 m and up to 9 deg a step, 1 cm range noise, the guess being the true motion with
// 5 % scale error and 0.02 rad heading bias. Scans are cast before the timed loop; after the
// last scan the odometry restarts (untimed). Counters: median_ms and p95_ms of add_scan, the
// share of accepted matches.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "core/scanmatch/laser_odometry.h"
#include "tests/core/scanmatch/scan_world_helpers.h"

namespace parkmap {
namespace {

struct Drive {
  std::vector<Pose2> truth;
  std::vector<LaserScan> scans;
};

Drive make_drive(int beams, double fov_rad) {
  Drive d;
  const test::World w = test::car_park();
  Pose2 p(-22.0, 0.5, 0.0);
  for (int i = 0; i < 300; ++i) {
    const double turn = (i % 100) < 90 ? 0.02 * std::sin(0.3 * i) : kPi / 10.0;
    p = p * Pose2(0.3, 0.0, turn);
    d.truth.push_back(p);
    d.scans.push_back(test::cast(w, p, beams, fov_rad, 30.0, 0.01, static_cast<unsigned>(i)));
  }
  return d;
}

void BM_LaserOdometryStep(benchmark::State& state) {
  const int beams = static_cast<int>(state.range(0));
  const double fov = state.range(1) != 0 ? 2.0 * kPi * (beams - 1) / beams : kPi;
  const Drive d = make_drive(beams, fov);
  const ScanMatchOptions options;
  LaserOdometry odom(options);
  std::vector<double> ms;
  size_t i = 0, accepted = 0;
  Pose2 estimate = d.truth[0];
  for (auto _ : state) {
    if (i == d.scans.size()) {
      state.PauseTiming();
      odom.reset();
      i = 0;
      estimate = d.truth[0];
      state.ResumeTiming();
    }
    Pose2 guess = estimate;
    if (i > 0) {
      const Pose2 m = d.truth[i - 1].between(d.truth[i]);
      guess = estimate * Pose2(1.05 * m.x, 1.05 * m.y, m.theta + 0.02);
    }
    const auto t0 = std::chrono::steady_clock::now();
    const ScanMatchResult r = odom.add_scan(d.scans[i], guess);
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    benchmark::DoNotOptimize(r.pose.x);
    estimate = r.pose;
    accepted += r.accepted() ? 1 : 0;
    ++i;
  }
  std::sort(ms.begin(), ms.end());
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["p95_ms"] = ms[ms.size() * 95 / 100];
  state.counters["accepted"] = static_cast<double>(accepted) / static_cast<double>(ms.size());
}
// Beams and field of view (0: 180 deg, 1: 360 deg).
BENCHMARK(BM_LaserOdometryStep)
    ->Args({181, 0})
    ->Args({361, 0})
    ->Args({721, 0})
    ->Args({360, 1})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace parkmap
