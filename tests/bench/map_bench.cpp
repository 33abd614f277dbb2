// Map construction (paper section 4): merging the particles' landmark hypotheses by
// data-association group into one map (merge_particle_hypotheses, to_map_vehicles), for 10, 100
// and 1000 particles holding 10 to 500 vehicle landmarks. The particles come from FastSLAM
// after a 10 m drive along the synthetic aisle of slam_world.h, so their maps have diverged
// (each particle updated its own copies of the landmarks it saw) and resampling has made some
// of them share versions, as in a real run.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/mapping/map_builder.h"
#include "core/pipeline/params.h"
#include "core/slam/fast_slam.h"
#include "tests/bench/slam_world.h"

namespace parkmap {
namespace {

using namespace bench;

void BM_MergeParticleHypotheses(benchmark::State& state) {
  Params params;
  params.slam.particles = static_cast<int>(state.range(0));
  const std::vector<Pose2> cars = car_row(static_cast<int>(state.range(1)));
  const double start_x = -5.0;
  FastSlam slam(params.slam);
  slam.update(observe(cars, Pose2(start_x, 0.0, 0.0), 0.0, params.slam, true), empty_scan(0.0));
  for (int k = 1; k <= kStepsPerDrive; ++k) {
    slam.predict(Pose2(kStepM, 0.0, 0.0));
    slam.update(observe(cars, Pose2(start_x + kStepM * k, 0.0, 0.0), params.slam.evidence_range_m,
                        params.slam),
                empty_scan(0.1 * k));
  }
  const LandmarkShape shape;
  size_t merged = 0;
  for (auto _ : state) {
    const auto m = merge_particle_hypotheses(slam.particles(), shape, params.mapping);
    auto vehicles = to_map_vehicles(m, params.vehicle);
    merged = vehicles.size();
    benchmark::DoNotOptimize(vehicles);
  }
  state.counters["particles"] = params.slam.particles;
  state.counters["landmarks"] = static_cast<double>(slam.best().landmarks.size());
  state.counters["map_vehicles"] = static_cast<double>(merged);
}
BENCHMARK(BM_MergeParticleHypotheses)
    ->ArgNames({"particles", "landmarks"})
    ->ArgsProduct({{10, 100, 1000}, {10, 100, 500}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace parkmap
