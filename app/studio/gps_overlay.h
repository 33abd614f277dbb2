#pragma once
// GPS fixes placed in the pipeline's world frame for the scene (issue 10, Victoria Park). The
// world frame starts at the first scan's pose and the GPS frame is east/north, so the two differ
// by an unknown rigid motion: the fixes inside the trajectory's time span are matched to it in
// time and the best rigid transform world -> GPS is fitted over the pairs
// (core/mapping/gps_eval.h, the same fit as `parkmap eval-gps`); its inverse places the matched
// fixes in the world. Pure C++; thread-compatible.
#include <Eigen/Core>
#include <vector>

#include "core/io/gps.h"
#include "core/slam/shared_path.h"

namespace parkmap::studio {

struct GpsOverlay {
  std::vector<Eigen::Vector2d> fixes_world;  // matched fixes, world frame, in time order
  double rmse_m = 0.0;                       // residual of the fit (what eval-gps prints)
};

// `trajectory`: robot poses in the world frame, in time order. `antenna_in_robot`: where the
// GPS position is read on the robot (robot frame; Victoria Park fits best at the laser's mount,
// docs/victoria_park.md). Fixes whose neighbouring poses are more than `max_gap_s` apart are
// left out. Fewer than 3 matched fixes give an empty overlay (no meaningful fit).
GpsOverlay align_gps(const SharedPath& trajectory, const std::vector<GpsFix>& fixes,
                     const Eigen::Vector2d& antenna_in_robot, double max_gap_s = 1.0);

}  // namespace parkmap::studio
