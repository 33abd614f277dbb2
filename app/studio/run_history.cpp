#include "app/studio/run_history.h"

#include <algorithm>

namespace parkmap::studio {

RunSample run_sample(const Frame& f, double t0_s) {
  RunSample s;
  s.t_s = f.t_s - t0_s;
  s.detect_ms = f.timings.detect_ms;
  s.slam_ms = f.timings.slam_ms;
  s.map_ms = f.timings.map_ms;
  s.neff = f.neff;
  if (f.scan_link) {
    s.link_scan = f.scan_link->scan;
    s.link_score = f.scan_link->match.score;
  }
  s.valid = true;
  return s;
}

void RunHistory::reset() {
  std::lock_guard lock(mutex_);
  samples_.clear();
  ++generation_;
}

void RunHistory::set(int64_t index, const RunSample& sample) {
  if (index < 0) return;
  std::lock_guard lock(mutex_);
  const auto i = static_cast<size_t>(index);
  if (samples_.size() <= i) samples_.resize(i + 1);
  samples_[i] = sample;
}

std::vector<RunSample> RunHistory::samples(int64_t first, int64_t last) const {
  std::lock_guard lock(mutex_);
  const int64_t lo = std::clamp<int64_t>(first, 0, std::ssize(samples_));
  const int64_t hi = std::clamp<int64_t>(last + 1, lo, std::ssize(samples_));
  return {samples_.begin() + lo, samples_.begin() + hi};
}

uint64_t RunHistory::generation() const {
  std::lock_guard lock(mutex_);
  return generation_;
}

}  // namespace parkmap::studio
