#pragma once
// The endpoints of a scan's beams in its sensor frame, LaserScan::point(i) for every i, from a
// table of the beams' directions kept while the scanner's geometry (first bearing, step, beam
// count) stays the same: clustering and split-and-merge (paper section 3, stage 1.1) each
// called sincos for every valid beam of every scan (the profile of session 6 in
// tests/bench/profile.md). The table holds std::cos / std::sin of scan.angle(i), so each point
// is bit for bit LaserScan::point(i).
#include <Eigen/Core>
#include <vector>

#include "core/scan/laser_scan.h"

namespace parkmap {

class BeamEndpoints {
 public:
  // Endpoint of every beam of `scan` (those of invalid beams are whatever their range gives).
  // Valid until the next call.
  const std::vector<Eigen::Vector2d>& of(const LaserScan& scan);
  // After of(scan): beam i's endpoint and unit direction (sensor frame), from the cached table.
  const Eigen::Vector2d& point(int i) const { return points_[static_cast<size_t>(i)]; }
  Eigen::Vector2d direction(int i) const {
    return {cos_[static_cast<size_t>(i)], sin_[static_cast<size_t>(i)]};
  }

 private:
  double angle_min_rad_ = 0.0;
  double angle_increment_rad_ = 0.0;
  std::vector<double> cos_, sin_;
  std::vector<Eigen::Vector2d> points_;
};

}  // namespace parkmap
