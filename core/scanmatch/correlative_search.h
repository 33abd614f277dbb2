#pragma once
// Correlative scan matching (Olson 2009, "Real-time correlative scan matching"): the pose in a
// window around an initial guess that maximises the scan's score against a distance grid, found
// exactly on the search lattice by branch-and-bound over translation (Hess et al. 2016, sec. V)
// and exhaustively over heading.
#include <Eigen/Core>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/scanmatch/distance_grid.h"
#include "core/scanmatch/scan_match_options.h"

namespace parkmap {

struct SearchResult {
  Pose2 pose;          // robot pose in the world frame, on the search lattice
  double score = 0.0;  // mean point score in [0, 1] at that pose (cell-centre distances)
  int nodes = 0;       // lattice nodes and bounds scored (work done, for benchmarks)
};

// points_robot: scan points in the robot frame. The lattice: headings guess.theta + k *
// angular_search_step_rad within +-angular_search_window_rad, translations guess + the grid's
// cell size times integers within +-linear_search_window_m. A point at distance d from the
// nearest segment scores exp(-d^2 / (2 kernel_sigma_m^2)), 0 beyond the grid's max distance.
// Among equal scores the node nearest to the guess wins (a corridor keeps the guess along it).
// An empty grid or no points give score 0 at the guess. Pure function of its inputs.
SearchResult correlative_search(const DistanceGrid& grid,
                                const std::vector<Eigen::Vector2d>& points_robot,
                                const Pose2& guess, const ScanMatchOptions& options);

// The same search restricted to lattice poses whose translation is at least min_distance_m
// from `away_from` (world frame): the best alternative to a match found there, to tell a unique
// match from one of a repeating structure (a row of cars every 2.5 m). Score 0 at the guess
// when the window holds no such pose. first_above_floor: the first pose found that scores above
// options.search_floor_score (tie penalty included), not the best one: enough to tell that an
// alternative that good exists, and it ends the search early when one does.
SearchResult correlative_search_away(const DistanceGrid& grid,
                                     const std::vector<Eigen::Vector2d>& points_robot,
                                     const Pose2& guess, const ScanMatchOptions& options,
                                     const Eigen::Vector2d& away_from, double min_distance_m,
                                     bool first_above_floor = false);

}  // namespace parkmap
