#pragma once
// Continuous refinement of a scan's pose against a submap: robust Gauss-Newton on point-to-line
// distances (Censi 2008, "An ICP variant using a point-to-line metric"), the line of each point
// being the submap segment stored in the distance grid's cell under it, plus a weak prior at the
// initial guess. Gives the covariance and the information per point of each direction, from which
// a degenerate geometry (a corridor, a single wall) is told.
#include <Eigen/Core>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/scanmatch/distance_grid.h"
#include "core/scanmatch/scan_match_options.h"

namespace parkmap {

struct Refinement {
  Pose2 pose;                  // refined robot pose, world frame
  Eigen::Matrix3d covariance;  // of (x, y, theta), world frame, m^2 / rad^2
  double score = 0.0;          // mean over all points of exp(-r^2 / 2 kernel_sigma^2), [0, 1]
  double rms_m = 0.0;          // robust rms residual of the points on a segment
  int inliers = 0;             // points within the grid's max distance of a segment
  // Information per point (unit residual variance) of the weakest translation direction, the
  // rotation marginalised out, and that direction (unit, world frame). 1 would be every point's
  // normal along it; a corridor gives about 0 along its axis.
  double min_translation_constraint = 0.0;
  Eigen::Vector2d weakest_direction = Eigen::Vector2d::Zero();
  // The same for rotation, the translation marginalised out: information per point divided by
  // the points' mean squared lever arm (about 0 in a round room seen from its centre).
  double rotation_constraint = 0.0;
};

// points_robot: scan points in the robot frame; start: the search result (world frame); prior:
// the initial guess, weighted with std linear_search_window_m / angular_search_window_rad (only
// the directions the scan does not constrain feel it). Residuals are Huber-weighted (huber_m);
// the covariance is s^2 times the inverse information, s the residual std floored at
// min_sigma_m, with the prior included, so an unconstrained direction reports about the window.
// Pure function of its inputs.
Refinement refine_pose(const DistanceGrid& grid, const std::vector<Eigen::Vector2d>& points_robot,
                       const Pose2& start, const Pose2& prior, const ScanMatchOptions& options);

}  // namespace parkmap
