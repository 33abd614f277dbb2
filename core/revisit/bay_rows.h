#pragma once
// Parking rows from aligned vehicles (issue 20 part 3): places (vehicle poses, world frame)
// grouped into straight rows of equally spaced bays. A row is grown from the nearest pair of
// aligned places whose direction is a row style (perpendicular or angled: the joining line at
// 30 deg or more to the axes; parallel: within 15 deg), adding the aligned place nearest along
// the line within row_lateral_m of it until none is left. The line's pitch is the peak of a
// periodogram of the members' positions along it; the line splits into rows where a gap is no
// whole number of pitches (a break: walkway, pillar) and each row's pitch and phase are a
// least-squares fit of its members' positions to whole bay indices.
#include <vector>

#include "core/geometry/pose2.h"
#include "core/revisit/bay_options.h"

namespace parkmap {

struct BayRowFit {
  std::vector<int> members;             // indices into the places, in order along the row
  std::vector<int> bay_of;              // bay index of each member (same order), from 0
  Eigen::Vector2d origin{0.0, 0.0};     // centre of bay 0
  Eigen::Vector2d direction{1.0, 0.0};  // unit, along the row (increasing bay index)
  double pitch_m = 0.0;                 // 0 for a place without an aligned neighbour
  double axis_rad = 0.0;                // the members' mean long axis, (-pi/2, pi/2]
  bool parallel = false;                // axis along the row
  int bays() const { return bay_of.empty() ? 0 : bay_of.back() + 1; }
  Eigen::Vector2d bay_centre(int k) const { return origin + k * pitch_m * direction; }
};

// Every place ends in exactly one row (a place without an aligned neighbour: a row of one).
std::vector<BayRowFit> fit_rows(const std::vector<Pose2>& places, const BayOptions& options);

}  // namespace parkmap
