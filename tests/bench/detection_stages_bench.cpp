// Vehicle detection stage by stage (issue 8; paper section 3) on one 361-beam car park scan from
// the simulator: clustering, split-and-merge, the pose histogram (3.1), stage-2 gating (3.2,
// 3.3) and the whole detection. The scan is the busiest of the first 400 scans of a garage lap
// (most segments), the worst case of a typical drive. BM_DetectGarageLapPerScan times every
// scan of that lap separately (thread CPU time) and reports the median and p95 per scan, the
// figure the issue-3 target (median <= 0.5 ms) is about.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <vector>

#include "core/detection/overlap_resolution.h"
#include "core/detection/pose_histogram_builder.h"
#include "core/detection/vehicle_detector.h"
#include "core/detection/vehicle_support.h"
#include "core/pipeline/params.h"
#include "core/scan/clustering.h"
#include "core/scan/split_and_merge.h"
#include "core/sim/presets.h"
#include "core/sim/simulator.h"

namespace parkmap {
namespace {

const std::vector<LaserScan>& garage_lap() {
  static const std::vector<LaserScan> scans = [] {
    SimOptions options;
    options.resolution_deg = 0.5;  // 361 beams
    options.scans = 400;
    Simulator sim(preset_layout("garage"), options, 1);
    std::vector<LaserScan> out;
    while (auto s = sim.next()) out.push_back(s->record.scan);
    return out;
  }();
  return scans;
}

const LaserScan& busiest_scan() {
  static const LaserScan scan = [] {
    const Params params;
    const LaserScan* best = nullptr;
    size_t most = 0;
    for (const auto& s : garage_lap()) {
      const auto clusters = cluster_beams(s, params.segmentation);
      const size_t n = split_and_merge(s, clusters.clusters, params.segmentation).size();
      if (best == nullptr || n > most) {
        most = n;
        best = &s;
      }
    }
    return *best;
  }();
  return scan;
}

double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

void BM_StageClustering(benchmark::State& state) {
  const LaserScan& scan = busiest_scan();
  const Params p;
  size_t clusters = 0;
  for (auto _ : state) {
    BeamClusters c = cluster_beams(scan, p.segmentation);
    clusters = c.clusters.size();
    benchmark::DoNotOptimize(c);
  }
  state.counters["beams"] = static_cast<double>(scan.size());
  state.counters["clusters"] = static_cast<double>(clusters);
}
BENCHMARK(BM_StageClustering)->Unit(benchmark::kMicrosecond);

void BM_StageSplitAndMerge(benchmark::State& state) {
  const LaserScan& scan = busiest_scan();
  const Params p;
  const BeamClusters c = cluster_beams(scan, p.segmentation);
  size_t segments = 0;
  for (auto _ : state) {
    auto segs = split_and_merge(scan, c.clusters, p.segmentation);
    segments = segs.size();
    benchmark::DoNotOptimize(segs);
  }
  state.counters["segments"] = static_cast<double>(segments);
}
BENCHMARK(BM_StageSplitAndMerge)->Unit(benchmark::kMicrosecond);

void BM_StageHistogram(benchmark::State& state) {
  const LaserScan& scan = busiest_scan();
  const Params p;
  const BeamClusters c = cluster_beams(scan, p.segmentation);
  const auto segments = split_and_merge(scan, c.clusters, p.segmentation);
  PoseHistogramBuilder builder(p.vehicle, p.histogram);
  size_t peaks = 0;
  for (auto _ : state) {
    auto found = builder.build(segments);
    peaks = found.size();
    benchmark::DoNotOptimize(found);
  }
  state.counters["segments"] = static_cast<double>(segments.size());
  state.counters["peaks"] = static_cast<double>(peaks);
}
BENCHMARK(BM_StageHistogram)->Unit(benchmark::kMicrosecond);

// Stage 2 for every stage-1 peak: edge filtering, support, free space (gate_hypothesis), then
// the overlap resolution between the hypotheses.
void BM_StageGating(benchmark::State& state) {
  const LaserScan& scan = busiest_scan();
  const Params p;
  const BeamClusters c = cluster_beams(scan, p.segmentation);
  const auto segments = split_and_merge(scan, c.clusters, p.segmentation);
  PoseHistogramBuilder builder(p.vehicle, p.histogram);
  std::vector<VehicleHypothesis> peaks;
  for (const auto& peak : builder.build(segments)) {
    VehicleHypothesis h;
    h.box = OrientedBox{peak.pose, p.vehicle.length_m, p.vehicle.width_m};
    h.peak_pose = peak.pose;
    h.score = peak.log_value;
    peaks.push_back(h);
  }
  int accepted = 0;
  for (auto _ : state) {
    std::vector<VehicleHypothesis> hs = peaks;
    for (auto& h : hs) gate_hypothesis(h, scan, segments, p.vehicle, p.gating);
    reject_overlapping(hs, p.gating);
    accepted = static_cast<int>(
        std::count_if(hs.begin(), hs.end(), [](const auto& h) { return h.accepted; }));
    benchmark::DoNotOptimize(hs);
  }
  state.counters["hypotheses"] = static_cast<double>(peaks.size());
  state.counters["accepted"] = accepted;
}
BENCHMARK(BM_StageGating)->Unit(benchmark::kMicrosecond);

void BM_StageWholeDetection(benchmark::State& state) {
  const LaserScan& scan = busiest_scan();
  const Params p;
  VehicleDetector detector(p.vehicle, p.segmentation, p.histogram, p.gating, p.structure);
  for (auto _ : state) {
    Detection d = detector.detect(scan);
    benchmark::DoNotOptimize(d);
  }
}
BENCHMARK(BM_StageWholeDetection)->Unit(benchmark::kMicrosecond);

// Every scan of the 400-scan garage lap once per iteration, each timed on the thread's CPU
// clock: median and p95 per scan over all iterations.
void BM_DetectGarageLapPerScan(benchmark::State& state) {
  const auto& scans = garage_lap();
  const Params p;
  VehicleDetector detector(p.vehicle, p.segmentation, p.histogram, p.gating, p.structure);
  std::vector<double> ms;
  for (auto _ : state) {
    for (const auto& s : scans) {
      const double t0 = thread_cpu_ms();
      Detection d = detector.detect(s);
      benchmark::DoNotOptimize(d);
      ms.push_back(thread_cpu_ms() - t0);
    }
  }
  std::sort(ms.begin(), ms.end());
  state.counters["scans"] = static_cast<double>(scans.size());
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["p95_ms"] = ms[ms.size() * 95 / 100];
  state.counters["max_ms"] = ms.back();
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(scans.size()));
}
BENCHMARK(BM_DetectGarageLapPerScan)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace parkmap
