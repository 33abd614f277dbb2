#pragma once
// What a run's occupancy grid (grid.png + grid.yaml beside map.json, core/grid/grid_map.h) says
// it observed: the record a map diff and bay inference use of where the sensor had a clear
// view. A free cell was seen through (beams crossed it to a return beyond), an occupied one
// held a return, an unknown one was never reached or lay in a shadow or under a map vehicle
// (the grid blanks its own map's vehicles). World frame of the grid's map, metres.
#include <string>
#include <vector>

#include "core/geometry/oriented_box.h"
#include "core/grid/grid_map.h"

namespace parkmap {

// The grid's cells inside a footprint, sampled at the grid's resolution.
struct FootprintView {
  int free = 0, occupied = 0, unknown = 0;
  int cells() const { return free + occupied + unknown; }
  double free_fraction() const { return cells() > 0 ? static_cast<double>(free) / cells() : 0.0; }
};

// The cells of `grid` at the points of a lattice of the grid's resolution covering `box`
// shrunk by shrink_m on every side (a side never below one cell); points outside the grid
// count as unknown.
FootprintView footprint_view(const GridMap& grid, const OrientedBox& box, double shrink_m);

// Whether two grids show the same static structure in one frame: each occupied cell of `a`
// that `b` observed (not unknown there) and that lies in none of the `exclude` boxes is
// compared; it disagrees when b has it free and no occupied cell of b lies within tolerance_m
// (the two runs' drift). Walls do not move, so a large disagreement means another car park or
// another frame; parked cars do (the part of a car outside its map box, a kerb behind a bay a
// car left), so the callers exclude the places of both maps' vehicles.
struct StructureAgreement {
  int compared = 0;
  int disagree = 0;
  double disagreement() const {
    return compared > 0 ? static_cast<double>(disagree) / compared : 0.0;
  }
};
StructureAgreement structure_agreement(const GridMap& a, const GridMap& b, double tolerance_m,
                                       const std::vector<OrientedBox>& exclude = {});
// The same over a's occupied cells within radius_m of `centre` only.
StructureAgreement structure_agreement_near(const GridMap& a, const GridMap& b, double tolerance_m,
                                            const Eigen::Vector2d& centre, double radius_m,
                                            const std::vector<OrientedBox>& exclude = {});

// When two maps' grids count as one car park in one frame (map diff, bays of several maps).
struct StructureCheckOptions {
  double tolerance_m = 0.3;  // the two runs' drift (structure_agreement)
  // With at least min_cells compared cells in a direction, more than max_disagreement of them
  // disagreeing refuses the pair. Measured on the simulated presets (scripts/study-revisit,
  // vehicle places excluded): 0-11 % for two visits whose maps stay within 0.3 m of the truth
  // (24 % on a campus lap), 36-64 % for two visits one of which drifted by a metre or more,
  // 64-97 % for two different car parks.
  double max_disagreement = 0.35;
  int min_cells = 200;
  // The same test around each place a diff would call left or arrived: within local_radius_m
  // of it, with at least local_min_cells compared, a disagreement beyond max_disagreement makes
  // it unobserved (the maps drifted apart there even if they agree as a whole).
  double local_radius_m = 10.0;
  int local_min_cells = 40;
  // The excluded place of a vehicle: its map box grown by this on every side. The model's
  // 4.5 m against cars of 3.8-6 m, the pose error, and the kerb behind a bay: a low kerb is hit
  // by few beams, so where a car left the next visit's beams clear it (at 0.8 m the local test
  // turned 15 % of the true departures into unobserved, at 2 m 1 %).
  double vehicle_margin_m = 2.0;
};

// The boxes of the vehicles grown by options.vehicle_margin_m: what the checks exclude.
std::vector<OrientedBox> vehicle_places(const std::vector<OrientedBox>& vehicles,
                                        const StructureCheckOptions& options);

// structure_agreement in both directions (a's cells outside places_a, b's outside places_b),
// returned in a_in_b / b_in_a; throws InputError naming what_a and what_b when either disagrees
// beyond options.max_disagreement.
void check_same_structure(const GridMap& a, const GridMap& b, const StructureCheckOptions& options,
                          const std::vector<OrientedBox>& places_a,
                          const std::vector<OrientedBox>& places_b, const std::string& what_a,
                          const std::string& what_b, StructureAgreement& a_in_b,
                          StructureAgreement& b_in_a);

}  // namespace parkmap
