#pragma once
// Test helper: exact ray-cast laser scans of a few obstacles (car boxes, walls, pillars) in the
// sensor frame, with optional deterministic range noise.
#include <vector>

#include "core/geometry/oriented_box.h"
#include "core/geometry/segment.h"
#include "core/scan/laser_scan.h"

namespace parkmap::test {

struct SyntheticWorld {
  std::vector<Segment> walls;  // obstacle edges, sensor frame
  void add_box(const OrientedBox& box);
  void add_wall(const Eigen::Vector2d& a, const Eigen::Vector2d& b);
};

// A scan of `beams` beams over [angle_min, angle_min + fov] with max range `max_range_m`;
// `noise_m` > 0 adds a deterministic pseudo-random range error in [-noise, noise].
LaserScan ray_cast(const SyntheticWorld& world, int beams = 361, double angle_min_rad = -1.5707963,
                   double fov_rad = 3.14159265, double max_range_m = 30.0, double noise_m = 0.0,
                   unsigned seed = 1);

// The segment of `scan` whose points lie on the line from `a` to `b` (within 5 cm), built from
// the beams that hit it: what split-and-merge would give for that side.
Segment seen_part(const LaserScan& scan, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

}  // namespace parkmap::test
