#include "core/tune/mapping_score.h"

#include <algorithm>
#include <limits>
#include <thread>

#include "core/detection/vehicle_detector.h"
#include "core/io/diagnostic.h"
#include "core/io/scan_points_export.h"
#include "core/pipeline/pipeline.h"

namespace parkmap {
namespace {

MappingScore run_case(const MappingCase& c, const Params& params, const std::function<bool()>& stop,
                      const MapEvalOptions& eval) {
  Pipeline pipeline(params);
  const bool detected = c.detections.size() == c.records.size();
  for (size_t i = 0; i < c.records.size(); ++i) {
    if (stop && stop()) return {};
    const ScanRecord& r = c.records[i];
    if (detected)
      pipeline.step(r.scan, r.odometry, c.detections[i]);
    else
      pipeline.step(r.scan, r.odometry);
  }
  const VehicleMap map = pipeline.build_map(c.name);
  return {evaluate_map(map.vehicles, c.truth.vehicles, c.considered, eval),
          evaluate_trajectory(map.trajectory, c.truth.trajectory)};
}

}  // namespace

MappingCase make_mapping_case(ScanSource& source, Truth truth, const MapEvalOptions& eval) {
  MappingCase c;
  c.name = source.name();
  if (truth.trajectory.empty())
    throw InputError(c.name + ": its truth has no trajectory: cannot tell what the log saw");
  std::vector<int> seen(truth.vehicles.size(), 0);
  constexpr double kAnyTime = std::numeric_limits<double>::infinity();  // first/last outside
  while (auto r = source.next()) {
    count_seen(r->scan, *pose_at(truth.trajectory, r->scan.t_s, kAnyTime), truth.vehicles, seen);
    c.records.push_back(std::move(*r));
  }
  if (c.records.empty()) throw InputError(c.name + ": no scans to map");
  for (int s : seen) c.considered.push_back(s >= eval.min_seen_scans);
  c.truth = std::move(truth);
  return c;
}

void precompute_detections(MappingCase& c, const Params& params) {
  VehicleDetector detector(params.vehicle, params.segmentation, params.histogram, params.gating,
                           params.structure);
  c.detections.clear();
  for (const ScanRecord& r : c.records)
    c.detections.push_back(std::make_shared<const Detection>(detector.detect(r.scan)));
}

std::vector<MappingScore> score_mapping(const std::vector<MappingCase>& cases, const Params& params,
                                        int jobs, const std::function<bool()>& stop,
                                        const MapEvalOptions& eval) {
  std::vector<MappingScore> scores(cases.size());
  jobs = std::clamp(jobs, 1, static_cast<int>(std::max<size_t>(1, cases.size())));
  auto work = [&](int t) {
    for (size_t k = static_cast<size_t>(t); k < cases.size(); k += static_cast<size_t>(jobs))
      scores[k] = run_case(cases[k], params, stop, eval);
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < jobs; ++t) threads.emplace_back(work, t);
  work(0);
  for (auto& th : threads) th.join();
  return scores;
}

double pooled_precision(const std::vector<MappingScore>& scores) {
  long matched = 0, vehicles = 0;
  for (const MappingScore& s : scores) matched += s.map.matched, vehicles += s.map.map_vehicles;
  return vehicles ? double(matched) / double(vehicles) : 1.0;
}

double pooled_recall(const std::vector<MappingScore>& scores) {
  long matched = 0, considered = 0;
  for (const MappingScore& s : scores)
    matched += s.map.matched_considered, considered += s.map.truth_considered;
  return considered ? double(matched) / double(considered) : 1.0;
}

}  // namespace parkmap
