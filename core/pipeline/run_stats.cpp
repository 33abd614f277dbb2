#include "core/pipeline/run_stats.h"

#include <algorithm>
#include <cmath>

namespace parkmap {

Quantiles quantiles(std::vector<double> v) {
  Quantiles q;
  if (v.empty()) return q;
  std::sort(v.begin(), v.end());
  double sum = 0.0;
  for (double x : v) sum += x;
  q.mean = sum / static_cast<double>(v.size());
  auto at = [&](double f) {
    const size_t i = static_cast<size_t>(std::floor(f * static_cast<double>(v.size() - 1) + 0.5));
    return v[std::min(i, v.size() - 1)];
  };
  q.median = at(0.5);
  q.p95 = at(0.95);
  q.max = v.back();
  return q;
}

void RunStats::add(const Frame& f) {
  detect_ms_.push_back(f.timings.detect_ms);
  slam_ms_.push_back(f.timings.slam_ms);
  total_ms_.push_back(f.timings.total_ms);
  if (f.map_index == f.index) {  // the map was rebuilt in this step
    map_ms_.push_back(f.timings.map_ms);
    ++map_runs_;
  }
  neff_.push_back(f.neff);
  resamples_ += f.resampled ? 1 : 0;
  if (f.detection) {
    accepted_ += f.detection->accepted_count();
    rejected_ +=
        static_cast<int64_t>(f.detection->hypotheses.size()) - f.detection->accepted_count();
  }
  rescued_ += static_cast<int64_t>(f.rescued.size());
  created_ += f.slam.created;
  removed_ += f.slam.removed;
  associated_ += f.slam.associated;
  landmarks_last_ = f.best_landmarks.size();
  landmarks_max_ = std::max(landmarks_max_, landmarks_last_);
  particles_ = static_cast<int>(f.particles.size());
  if (f.scan_match) {
    ++match_status_[static_cast<size_t>(f.scan_match->status)];
    matches_used_ += f.scan_match_used ? 1 : 0;
    score_sum_ += f.scan_match->score;
    match_ms_.push_back(f.scan_match_ms);
  }
}

nlohmann::json RunStats::scan_matching_json() const {
  const int64_t matches = static_cast<int64_t>(match_ms_.size());
  nlohmann::json rejected = {{"total", matches - matches_used_}};
  for (ScanMatchStatus s : {ScanMatchStatus::kTooFewPoints, ScanMatchStatus::kEmptySubmap,
                            ScanMatchStatus::kLowScore}) {
    rejected[to_string(s)] = match_status_[static_cast<size_t>(s)];
  }
  const Quantiles ms = quantiles(match_ms_);
  return {{"matches", matches},
          {"used", matches_used_},
          {"degenerate", match_status_[static_cast<size_t>(ScanMatchStatus::kDegenerate)]},
          {"rejected", rejected},
          {"mean_score", matches ? score_sum_ / static_cast<double>(matches) : 0.0},
          {"ms", {{"mean", ms.mean}, {"median", ms.median}, {"p95", ms.p95}}}};
}

nlohmann::json RunStats::to_json(double wall_s, int64_t map_vehicles) const {
  auto q = [](const std::vector<double>& v) {
    const Quantiles s = quantiles(v);
    return nlohmann::json{{"mean", s.mean}, {"median", s.median}, {"p95", s.p95}, {"max", s.max}};
  };
  const int64_t n = scans();
  double map_total = 0.0;
  for (double x : map_ms_) map_total += x;
  nlohmann::json map = q(map_ms_);
  map["runs"] = map_runs_;
  map["per_scan_mean"] = n ? map_total / static_cast<double>(n) : 0.0;
  const Quantiles ne = quantiles(neff_);
  return {
      {"scans", n},
      {"wall_s", wall_s},
      {"scans_per_second", wall_s > 0.0 ? static_cast<double>(n) / wall_s : 0.0},
      {"particles", particles_},
      {"stage_ms",
       {{"detect", q(detect_ms_)}, {"slam", q(slam_ms_)}, {"map", map}, {"total", q(total_ms_)}}},
      {"neff",
       {{"mean", ne.mean},
        {"median", ne.median},
        {"min", neff_.empty() ? 0.0 : *std::min_element(neff_.begin(), neff_.end())},
        {"final", neff_.empty() ? 0.0 : neff_.back()}}},
      {"resamples", resamples_},
      {"observations",
       {{"accepted", accepted_},
        {"rejected", rejected_},
        {"rescued", rescued_},
        {"associated_particle_updates", associated_},
        {"landmarks_started", created_},
        {"landmarks_removed", removed_}}},
      {"landmarks",
       {{"best_particle_final", landmarks_last_}, {"best_particle_max", landmarks_max_}}},
      {"map_vehicles", map_vehicles},
      {"scan_matching", scan_matching_json()},
  };
}

}  // namespace parkmap
