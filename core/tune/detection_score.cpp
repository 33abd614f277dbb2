#include "core/tune/detection_score.h"

#include <algorithm>
#include <cstdio>
#include <thread>

#include "core/detection/vehicle_detector.h"
#include "core/io/diagnostic.h"
#include "core/io/scan_points_export.h"

namespace parkmap {
namespace {

struct ScanRef {
  const DetectionCase* c;
  size_t i;
};

}  // namespace

DetectionCase make_detection_case(ScanSource& source, const Truth& truth,
                                  const std::string& truth_name, int every,
                                  const DetectionMatchOptions& match) {
  if (every < 1) every = 1;
  DetectionCase c;
  c.name = source.name();
  int64_t index = 0;
  for (; auto r = source.next(); ++index) {
    if (index % every != 0) continue;
    const std::optional<Pose2> robot = pose_at(truth.trajectory, r->scan.t_s);
    if (!robot) {
      char t[32];
      std::snprintf(t, sizeof t, "%.3f", r->scan.t_s);
      throw InputError(truth_name + ": no truth pose near t_s=" + t + " (scan " +
                       std::to_string(index) + " of " + c.name + ")");
    }
    c.vehicles.push_back(vehicles_in_sensor_frame(truth.vehicles, *robot, r->scan.sensor_in_robot));
    c.seen.push_back(seen_vehicles(r->scan, c.vehicles.back(), match));
    c.scans.push_back(std::move(r->scan));
  }
  if (c.scans.empty()) throw InputError(c.name + ": no scans to evaluate");
  return c;
}

DetectionEval score_detection(const std::vector<DetectionCase>& cases, const Params& params,
                              int jobs, const std::function<bool()>& stop,
                              const DetectionMatchOptions& match) {
  std::vector<ScanRef> all;
  for (const DetectionCase& c : cases)
    for (size_t i = 0; i < c.scans.size(); ++i) all.push_back({&c, i});
  jobs = std::clamp(jobs, 1, static_cast<int>(std::max<size_t>(1, all.size())));
  // Interleaved shares (scan k to thread k mod jobs): neighbouring scans cost alike, so the
  // threads finish together. Each thread counts on its own; the counts are exact integers, so
  // precision, recall and the objective do not depend on `jobs` (the error sums may, in their
  // last bits).
  std::vector<DetectionEval> part(static_cast<size_t>(jobs));
  auto work = [&](int t) {
    VehicleDetector detector(params.vehicle, params.segmentation, params.histogram, params.gating,
                             params.structure);
    for (size_t k = static_cast<size_t>(t); k < all.size(); k += static_cast<size_t>(jobs)) {
      if (stop && stop()) return;
      const ScanRef& s = all[k];
      const Detection d = detector.detect(s.c->scans[s.i]);
      accumulate_detection(s.c->seen[s.i], d, s.c->vehicles[s.i], match,
                           part[static_cast<size_t>(t)]);
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < jobs; ++t) threads.emplace_back(work, t);
  work(0);
  for (auto& th : threads) th.join();
  DetectionEval total;
  for (const DetectionEval& p : part) {
    total.scans += p.scans;
    total.stage1 += p.stage1;
    total.stage2 += p.stage2;
  }
  return total;
}

double f1_score(double precision, double recall) {
  const double s = precision + recall;
  return s > 0.0 ? 2.0 * precision * recall / s : 0.0;
}

double tune_objective(double precision, double recall, const TuneObjectiveOptions& options) {
  const double shortfall = std::max(0.0, options.precision_floor - precision);
  return f1_score(precision, recall) - options.floor_penalty * shortfall;
}

}  // namespace parkmap
