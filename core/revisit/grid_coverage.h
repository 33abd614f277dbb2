#pragma once
// What a run's occupancy grid (grid.png + grid.yaml beside map.json, core/grid/grid_map.h) says
// it observed: the record a map diff and bay inference use of where the sensor had a clear
// view. A free cell was seen through (beams crossed it to a return beyond), an occupied one
// held a return, an unknown one was never reached or lay in a shadow or under a map vehicle
// (the grid blanks its own map's vehicles). World frame of the grid's map, metres.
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

}  // namespace parkmap
