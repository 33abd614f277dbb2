#include "core/scanmatch/local_submap.h"

#include <algorithm>

namespace parkmap {

namespace {

// Two coarse levels (4 and 16 fine cells by default) let the search prune a +-0.5 m window in
// two steps; more levels would bound too loosely to prune (the doubled window of each bound).
constexpr int kCoarseLevels = 2;

DistanceGrid make_grid(const ScanMatchOptions& o) {
  return DistanceGrid(o.resolution_m, o.field_max_distance_m, std::max(2, o.coarse_factor),
                      kCoarseLevels, std::max(o.resolution_m, o.line_tolerance_m));
}

}  // namespace

LocalSubmap::LocalSubmap(const ScanMatchOptions& options)
    : options_(options), grids_{make_grid(options), make_grid(options)} {}

void LocalSubmap::clear() {
  for (int g = 0; g < 2; ++g) {
    grids_[g].clear();
    counts_[g] = 0;
  }
  older_ = 0;
  poses_.clear();
  returns_.clear();
}

void LocalSubmap::insert(const ScanPoints& scan, const Pose2& pose) {
  const int n = std::max(2, options_.submap_scans);
  const int newer = 1 - older_;
  if (counts_[older_] >= n) {
    // The older grid is full: the newer one (n / 2 scans) takes over and a fresh one starts.
    grids_[older_].clear();
    counts_[older_] = 0;
    older_ = newer;
    while (static_cast<int>(poses_.size()) > counts_[older_]) {
      poses_.pop_front();
      returns_.pop_front();
    }
  }
  grids_[older_].insert(scan.outline, pose);
  ++counts_[older_];
  // The second grid starts half way, so that it is half full when it takes over.
  if (counts_[older_] > n / 2) {
    grids_[1 - older_].insert(scan.outline, pose);
    ++counts_[1 - older_];
  }
  poses_.push_back(pose);
  const PoseFrame frame(pose);
  std::vector<Eigen::Vector2d>& world = returns_.emplace_back();
  world.reserve(scan.returns.size());
  for (const Eigen::Vector2d& p : scan.returns) world.push_back(frame.transform(p));
}

std::vector<Eigen::Vector2d> LocalSubmap::points(size_t skip_newest, size_t max_points) const {
  const size_t scans = returns_.size() - std::min(skip_newest, returns_.size());
  size_t n = 0;
  for (size_t i = 0; i < scans; ++i) n += returns_[i].size();
  // Thinned while collecting: the studio's view asks for 1500 of up to ~7000 per update step.
  const size_t stride = max_points == SIZE_MAX || max_points == 0 ? 1 : n / max_points + 1;
  std::vector<Eigen::Vector2d> out;
  out.reserve(n / stride + 1);
  size_t k = 0;      // index of the next return to keep, over all the scans' returns
  size_t first = 0;  // index of this scan's first return
  for (size_t i = 0; i < scans; ++i) {
    const auto& r = returns_[i];
    for (; k < first + r.size(); k += stride) out.push_back(r[k - first]);
    first += r.size();
  }
  return out;
}

}  // namespace parkmap
