#pragma once
// Scene-layer builders for laser scans: the current scan coloured by cluster, and the decaying
// cloud of past scans. World frame (origin = pose of the first scan), metres.
#include <Eigen/Core>
#include <deque>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/scan/laser_scan.h"
#include "widgets/scene/poly_builder.h"

namespace parkmap {

// The valid beam endpoints of `scan` in the world frame, given the sensor's world pose.
std::vector<Eigen::Vector2d> scan_points_world(const LaserScan& scan, const Pose2& sensor_world);

// Adds the valid points of `scan` coloured by `beam_cluster` (per beam, -1 = unclustered;
// empty = all unclustered).
void add_scan_points(PolyBuilder& out, const LaserScan& scan, const Pose2& sensor_world,
                     const std::vector<int>& beam_cluster, double z);

// Points of the last `capacity` scans; older scans fade (alpha falls linearly to ~15 %).
class ScanHistory {
 public:
  explicit ScanHistory(int capacity = 60) : capacity_(capacity) {}
  void set_capacity(int scans);
  int capacity() const { return capacity_; }
  // Adds scan `index`; an index not after the last one restarts the history (seek backwards).
  void add(int index, std::vector<Eigen::Vector2d> world_points);
  void clear() { scans_.clear(); }
  int size() const { return static_cast<int>(scans_.size()); }
  void build(PolyBuilder& out, double z) const;

 private:
  struct Entry {
    int index;
    std::vector<Eigen::Vector2d> points;
  };
  int capacity_;
  std::deque<Entry> scans_;
};

}  // namespace parkmap
