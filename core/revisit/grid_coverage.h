#pragma once
// What a run's occupancy grid (grid.png + grid.yaml beside map.json, core/grid/grid_map.h) says
// it observed: the record a map diff and bay inference use of where the sensor had a clear
// view. A free cell was seen through (beams crossed it to a return beyond), an occupied one
// held a return, an unknown one was never reached or lay in a shadow or under a map vehicle
// (the grid blanks its own map's vehicles). World frame of the grid's map, metres.
#include <string>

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
// that `b` observed (not unknown there) is compared; it disagrees when b has it free and no
// occupied cell of b lies within tolerance_m (the two runs' drift). Walls do not move, so a
// large disagreement means another car park or another frame.
struct StructureAgreement {
  int compared = 0;
  int disagree = 0;
  double disagreement() const {
    return compared > 0 ? static_cast<double>(disagree) / compared : 0.0;
  }
};
StructureAgreement structure_agreement(const GridMap& a, const GridMap& b, double tolerance_m);

// When two maps' grids count as one car park in one frame (map diff, bays of several maps).
struct StructureCheckOptions {
  double tolerance_m = 0.3;  // the two runs' drift (structure_agreement)
  // With at least min_cells compared cells in a direction, more than max_disagreement of them
  // disagreeing refuses the pair. The simulated presets: 1-3 % for two visits whose maps stay
  // within 0.3 m of the truth, 37-61 % for two visits one of which drifted by more than a
  // metre, 71-96 % for two different car parks.
  double max_disagreement = 0.35;
  int min_cells = 200;
};

// structure_agreement in both directions, returned in a_in_b / b_in_a; throws InputError
// naming what_a and what_b when either disagrees beyond options.max_disagreement.
void check_same_structure(const GridMap& a, const GridMap& b, const StructureCheckOptions& options,
                          const std::string& what_a, const std::string& what_b,
                          StructureAgreement& a_in_b, StructureAgreement& b_in_a);

}  // namespace parkmap
