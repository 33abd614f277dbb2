// One FastSLAM step (paper sections 2 and 4: predict with odometry, per-particle association,
// FastSLAM 2.0 proposal, EKF updates, negative evidence, resampling) on a state that already
// holds N vehicle landmarks, for 10, 100 and 1000 particles (issue 4 and issue 8: time per step
// must grow no faster than log(landmarks)).
//
// The world: two facing rows of perpendicular cars, one every 2.5 m on both sides of a
// straight aisle (y = +-6 m), centred on x = 0; N cars make a strip N/2 * 2.5 m long, so the
// density around the robot is the same for every N and only the map's size changes (for
// N = 10 the strip is shorter than the sensor's view: fewer observations, see the counter).
// The state is built by one update that observes all N cars from the start pose. The timed loop
// then drives 0.25 m per step along the aisle (every step is a filter update) observing the
// cars within evidence range ahead, exactly; after 40 steps the state is restored from the
// snapshot (untimed), so every sample times the same kind of step.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/pipeline/params.h"
#include "core/slam/fast_slam.h"
#include "tests/bench/slam_world.h"

namespace parkmap {
namespace {

using namespace bench;

// Times steps with `particles` particles on a map of `landmarks` cars, the scans having a
// maximum range of `max_range_m`.
void time_steps(benchmark::State& state, int particles, int landmarks, double max_range_m) {
  Params params;
  params.slam.particles = particles;
  const std::vector<Pose2> cars = car_row(landmarks);
  const double start_x = -5.0;

  FastSlam built(params.slam);
  built.update(observe(cars, Pose2(start_x, 0.0, 0.0), 0.0, params.slam, true),
               empty_scan(0.0, max_range_m));
  const size_t stored = built.best().landmarks.size();

  // The drive's observations, computed once (not timed).
  std::vector<std::vector<LandmarkObservation>> drive;
  std::vector<LaserScan> scans;
  for (int k = 1; k <= kStepsPerDrive; ++k) {
    drive.push_back(observe(cars, Pose2(start_x + kStepM * k, 0.0, 0.0),
                            params.slam.evidence_range_m, params.slam));
    scans.push_back(empty_scan(0.1 * k, max_range_m));
  }

  FastSlam slam = built;
  int step = 0;
  double observed = 0.0;
  int64_t updates = 0;
  for (auto _ : state) {
    if (step == kStepsPerDrive) {
      state.PauseTiming();
      slam = built;
      step = 0;
      state.ResumeTiming();
    }
    const auto& obs = drive[static_cast<size_t>(step)];
    slam.predict(Pose2(kStepM, 0.0, 0.0));
    SlamUpdate u = slam.update(obs, scans[static_cast<size_t>(step)]);
    ++step;
    benchmark::DoNotOptimize(u);
    observed += static_cast<double>(obs.size());
    ++updates;
  }
  state.counters["particles"] = params.slam.particles;
  state.counters["landmarks"] = static_cast<double>(stored);
  state.counters["obs_per_step"] = updates > 0 ? observed / static_cast<double>(updates) : 0.0;
  state.counters["landmarks_end"] = static_cast<double>(slam.best().landmarks.size());
}

void BM_FastSlamStep(benchmark::State& state) {
  time_steps(state, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), 30.0);
}
BENCHMARK(BM_FastSlamStep)
    ->ArgNames({"particles", "landmarks"})
    ->ArgsProduct({{10, 100, 1000}, {10, 30, 100, 300, 500}})
    ->Args({100, 1000})
    ->Args({100, 2000})
    ->Unit(benchmark::kMicrosecond);

// The same step (100 particles, 500 landmarks) with scans of 15, 30 and 80 m maximum range:
// negative evidence visits every landmark within max(max range, evidence_range_m = 15 m) plus a
// car length, so this shows what a query limited to the evidence range would save
// (tests/bench/profile.md, finding 2).
void BM_FastSlamStepScanRange(benchmark::State& state) {
  time_steps(state, 100, 500, static_cast<double>(state.range(0)));
  state.counters["max_range_m"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_FastSlamStepScanRange)
    ->ArgName("max_range_m")
    ->Arg(15)
    ->Arg(30)
    ->Arg(80)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace parkmap
