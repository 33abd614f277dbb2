#pragma once
// Which truth vehicles a scan "sees" (issue 3's definition, used to score detection recall):
// a vehicle is seen when beams hit at least min_side_m of each of two adjacent sides of its
// box. Works from a scan and the truth alone (no scene), so it applies to any log with truth.
#include <vector>

#include "core/geometry/oriented_box.h"
#include "core/geometry/pose2.h"
#include "core/scan/laser_scan.h"

namespace parkmap {

struct SideCoverage {
  double extent_m[4] = {0, 0, 0, 0};  // hit extent along the sides +x (front), +y, -x, -y
  int points = 0;                     // beam endpoints attributed to the vehicle
  // Whether two adjacent sides are each covered over at least min_side_m.
  bool two_sides(double min_side_m) const {
    for (int k = 0; k < 4; ++k) {
      if (extent_m[k] >= min_side_m && extent_m[(k + 1) % 4] >= min_side_m) return true;
    }
    return false;
  }
};

// Coverage of each vehicle (same order as `vehicles`, world frame) by the valid beams of
// `scan` taken at `robot_pose` (world frame). A beam endpoint counts for a side when it lies
// within tolerance_m of the side's line and within its extent (+ tolerance): this absorbs
// range noise and the rounded corners of real bodies.
std::vector<SideCoverage> side_coverage(const LaserScan& scan, const Pose2& robot_pose,
                                        const std::vector<OrientedBox>& vehicles,
                                        double tolerance_m = 0.15);

// seen[i] = side_coverage(...)[i].two_sides(min_side_m).
std::vector<bool> seen_vehicles(const LaserScan& scan, const Pose2& robot_pose,
                                const std::vector<OrientedBox>& vehicles, double min_side_m = 0.5,
                                double tolerance_m = 0.15);

}  // namespace parkmap
