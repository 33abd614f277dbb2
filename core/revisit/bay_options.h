#pragma once
// Options of the bay inference (bay_rows.h, bays.h). Metres, radians.
#include "core/geometry/angle.h"
#include "core/revisit/grid_coverage.h"

namespace parkmap {

struct BayOptions {
  // Vehicles of different maps this close (centre and axis) are one place seen twice.
  double same_place_m = 0.8;
  double same_place_angle_rad = deg2rad(15.0);
  // Row members: axes within this of the row's, centres within row_lateral_m of its line
  // (the map's pose error and cars of different lengths aligned at their back).
  double aligned_angle_rad = deg2rad(12.0);
  double row_lateral_m = 0.8;
  // The spacing across the car axes of neighbouring bays (pitch x sin(angle) of a
  // perpendicular or angled row; the simulator's presets: 2.5 m) ...
  double bay_width_min_m = 2.2;
  double bay_width_max_m = 3.4;
  // ... and the pitch of a parallel row (a row whose axis is within 15 deg of its direction).
  double parallel_pitch_min_m = 4.8;
  double parallel_pitch_max_m = 7.5;
  // Where several pitches fit the places equally well (two places), the nearest to these.
  double nominal_bay_width_m = 2.5;
  double nominal_parallel_pitch_m = 6.0;
  // Free bays fill a gap between two row members only when the gap is a whole number of
  // pitches (within gap_tolerance pitches) and holds at most max_gap_bays bays.
  double gap_tolerance = 0.3;
  int max_gap_bays = 6;
  // A bay is seen free when at least this fraction of its footprint (its box less
  // footprint_shrink_m on each side) is free in the grid (grid_coverage.h).
  double clear_view_fraction = 0.5;
  double footprint_shrink_m = 0.3;
  // Several maps with grids: each map's grid and the last's must show one car park in one
  // frame (grid_coverage.h), or the union of their bays would double every bay.
  StructureCheckOptions structure;
};

}  // namespace parkmap
