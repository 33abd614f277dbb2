// The whole pipeline (DESIGN.md data flow: detection, rescue 4.1, FastSLAM, map construction
// every mapping.merge_every_scans scans) in scans per second of CPU time, for 10, 100 and 1000
// particles (issue 4 targets: >= 1000 scans/s with 100 particles, >= 100 scans/s with 1000).
// The log is the garage preset at 0.5 deg (361 beams, seed 1): its first 1500 scans (40 s of
// driving, the loop around the double row), simulated once in memory; every iteration runs a
// fresh Pipeline over all of them.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/pipeline/params.h"
#include "core/pipeline/pipeline.h"
#include "core/sim/presets.h"
#include "core/sim/simulator.h"

namespace parkmap {
namespace {

const std::vector<ScanRecord>& garage_log() {
  static const std::vector<ScanRecord> log = [] {
    SimOptions options;
    options.resolution_deg = 0.5;
    options.scans = 1500;
    Simulator sim(preset_layout("garage"), options, 1);
    std::vector<ScanRecord> out;
    while (auto s = sim.next()) out.push_back(s->record);
    return out;
  }();
  return log;
}

void BM_PipelineGarage(benchmark::State& state) {
  const auto& log = garage_log();
  Params params;
  params.slam.particles = static_cast<int>(state.range(0));
  size_t map_vehicles = 0;
  for (auto _ : state) {
    Pipeline pipeline(params);
    for (const auto& r : log) benchmark::DoNotOptimize(pipeline.step(r.scan, r.odometry));
    map_vehicles = pipeline.build_map().vehicles.size();
  }
  state.counters["particles"] = params.slam.particles;
  state.counters["scans"] = static_cast<double>(log.size());
  state.counters["map_vehicles"] = static_cast<double>(map_vehicles);
  state.counters["scans_per_s"] =
      benchmark::Counter(static_cast<double>(log.size()) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(log.size()));
}
BENCHMARK(BM_PipelineGarage)
    ->ArgName("particles")
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace parkmap
