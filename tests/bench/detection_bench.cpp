// Vehicle detection on one 361-beam car park scan (issue 3 target: median <= 0.5 ms for the
// whole detection on one core). The scan comes from the simulator's garage preset at 0.5 deg.
#include <benchmark/benchmark.h>

#include "core/detection/vehicle_detector.h"
#include "core/pipeline/params.h"
#include "core/scan/clustering.h"
#include "core/scan/split_and_merge.h"
#include "core/sim/presets.h"
#include "core/sim/simulator.h"

namespace parkmap {
namespace {

// A busy scan: the one with the most segments among the first 400 of a garage lap.
const LaserScan& car_park_scan() {
  static const LaserScan scan = [] {
    SimOptions options;
    options.resolution_deg = 0.5;  // 361 beams
    options.scans = 400;
    Simulator sim(preset_layout("garage"), options, 1);
    const Params params;
    LaserScan best;
    size_t most = 0;
    while (auto s = sim.next()) {
      const auto clusters = cluster_beams(s->record.scan, params.segmentation);
      const size_t n =
          split_and_merge(s->record.scan, clusters.clusters, params.segmentation).size();
      if (n > most) {
        most = n;
        best = s->record.scan;
      }
    }
    return best;
  }();
  return scan;
}

void BM_DetectCarParkScan(benchmark::State& state) {
  const LaserScan& scan = car_park_scan();
  const Params p;
  VehicleDetector detector(p.vehicle, p.segmentation, p.histogram, p.gating, p.structure);
  size_t hypotheses = 0, accepted = 0, segments = 0;
  for (auto _ : state) {
    Detection d = detector.detect(scan);
    hypotheses = d.hypotheses.size();
    accepted = static_cast<size_t>(d.accepted_count());
    segments = d.segments.size();
    benchmark::DoNotOptimize(d);
  }
  state.counters["beams"] = scan.size();
  state.counters["segments"] = static_cast<double>(segments);
  state.counters["hypotheses"] = static_cast<double>(hypotheses);
  state.counters["accepted"] = static_cast<double>(accepted);
}
BENCHMARK(BM_DetectCarParkScan)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

void BM_SegmentCarParkScan(benchmark::State& state) {
  const LaserScan& scan = car_park_scan();
  const Params p;
  for (auto _ : state) {
    const auto clusters = cluster_beams(scan, p.segmentation);
    auto segs = split_and_merge(scan, clusters.clusters, p.segmentation);
    benchmark::DoNotOptimize(segs);
  }
}
BENCHMARK(BM_SegmentCarParkScan)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace parkmap
