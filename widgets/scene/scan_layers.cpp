#include "widgets/scene/scan_layers.h"

#include <algorithm>

#include "widgets/palette.h"

namespace parkmap {

std::vector<Eigen::Vector2d> scan_points_world(const LaserScan& scan, const Pose2& sensor_world) {
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(scan.ranges_m.size());
  for (int i = 0; i < scan.size(); ++i) {
    if (scan.is_valid(i)) pts.push_back(sensor_world.transform(scan.point(i)));
  }
  return pts;
}

void add_scan_points(PolyBuilder& out, const LaserScan& scan, const Pose2& sensor_world,
                     const std::vector<int>& beam_cluster, double z) {
  for (int i = 0; i < scan.size(); ++i) {
    if (!scan.is_valid(i)) continue;
    const int c =
        static_cast<size_t>(i) < beam_cluster.size() ? beam_cluster[static_cast<size_t>(i)] : -1;
    out.add_point(sensor_world.transform(scan.point(i)), palette::cluster(c), z);
  }
}

void ScanHistory::set_capacity(int scans) {
  capacity_ = std::max(1, scans);
  while (static_cast<int>(scans_.size()) > capacity_) scans_.pop_front();
}

void ScanHistory::add(int index, std::vector<Eigen::Vector2d> world_points) {
  if (!scans_.empty() && index <= scans_.back().index) scans_.clear();
  scans_.push_back({index, std::move(world_points)});
  while (static_cast<int>(scans_.size()) > capacity_) scans_.pop_front();
}

void ScanHistory::build(PolyBuilder& out, double z) const {
  if (scans_.empty()) return;
  const int newest = scans_.back().index;
  QColor c = palette::history_points();
  for (const auto& e : scans_) {
    // Decay with age in scans: the newest is opaque, the oldest kept ~15 %.
    const double age = static_cast<double>(newest - e.index) / std::max(1, capacity_);
    c.setAlphaF(static_cast<float>(std::clamp(1.0 - 0.85 * age, 0.15, 1.0)));
    for (const auto& p : e.points) out.add_point(p, c, z);
  }
}

}  // namespace parkmap
