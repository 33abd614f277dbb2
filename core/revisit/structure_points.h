#pragma once
// The surfaces a run saw, as points in its world frame (issue 20): what structure.csv holds and
// a later visit localises against. Every update step's surfaces (the scan matcher's outline of
// its scan, RefinementStep::scan_points) placed by the run's final path, sampled and thinned to
// one point per cell.
#include <Eigen/Core>
#include <vector>

#include "core/geometry/timed_pose.h"
#include "core/grid/grid_map.h"
#include "core/mapping/refinement_step.h"

namespace parkmap {

// `trajectory`: one pose per scan of the run (the refined trajectory.csv), indexed by each
// step's scan. Steps without kept points add nothing. The first sample in each cell_m square is
// kept, in step order. Pure function.
std::vector<Eigen::Vector2d> structure_points(const RefinementSteps& steps,
                                              const Trajectory& trajectory, double cell_m = 0.05);

// The centres of a grid's occupied cells (a saved map without structure.csv: a thinner record,
// as the grid keeps a surface only where hits outweigh the rays through it).
std::vector<Eigen::Vector2d> occupied_cell_centres(const GridMap& grid);

}  // namespace parkmap
