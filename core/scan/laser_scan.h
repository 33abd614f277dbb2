#pragma once
// One 2D laser scan in its sensor frame (x forward, y left), ranges in metres.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/geometry/pose2.h"

namespace parkmap {

struct LaserScan {
  double t_s = 0.0;                  // receive/measurement time, seconds
  double angle_min_rad = 0.0;        // bearing of beam 0 in the sensor frame
  double angle_increment_rad = 0.0;  // bearing step between consecutive beams
  double max_range_m = 30.0;         // ranges >= this are "no return"
  std::vector<float> ranges_m;       // one per beam
  std::vector<uint8_t> valid;        // 1 when the beam returned a usable range
  Pose2 sensor_in_robot;             // mounting pose of the scanner in the robot frame

  int size() const { return static_cast<int>(ranges_m.size()); }
  double angle(int i) const { return angle_min_rad + angle_increment_rad * i; }
  double field_of_view_rad() const {
    return ranges_m.empty() ? 0.0
                            : angle_increment_rad * (static_cast<double>(ranges_m.size()) - 1);
  }
  bool is_valid(int i) const { return valid[static_cast<size_t>(i)] != 0; }
  // Beam endpoint in the sensor frame.
  Eigen::Vector2d point(int i) const {
    const double a = angle(i), r = ranges_m[static_cast<size_t>(i)];
    return {r * std::cos(a), r * std::sin(a)};
  }
  // Fills `valid` from the ranges: finite, > 0 and below max range.
  void mark_valid_by_range() {
    valid.resize(ranges_m.size());
    for (size_t i = 0; i < ranges_m.size(); ++i) {
      const float r = ranges_m[i];
      valid[i] = std::isfinite(r) && r > 0.0f && r < max_range_m ? 1 : 0;
    }
  }
};

}  // namespace parkmap
