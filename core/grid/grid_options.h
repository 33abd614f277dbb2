#pragma once
// The occupancy grid of the static structure (issue 18 part 4, beyond the paper): log-odds ray
// casting of the scans along the final trajectory (core/grid/occupancy_grid.h). Metres.
#include "core/geometry/field_spec.h"

namespace parkmap {

struct GridOptions {
  bool enabled = true;  // `parkmap run` writes grid.png + grid.yaml
  // 5 cm: the LMS's range noise (~1-3 cm) and the scan matcher's cell (scanmatch.resolution_m);
  // a 100 x 60 m floor is a 2000 x 1200 image. Coarser cells merge a kerb with the car beside it.
  double resolution_m = 0.05;
  // Log-odds added at a beam's return (0.85: p = 0.7) and subtracted in every cell the beam
  // crosses before it (0.4: p = 0.4), at most once per cell and scan; a cell hit by a scan is
  // not also cleared by it. Clamped to +-max_log_odds so a parked car that leaves is cleared by a
  // few later scans, not by as many as saw it.
  double hit_log_odds = 0.85;
  double miss_log_odds = 0.4;
  double max_log_odds = 3.5;
  // A cell is occupied above this probability, free below free_probability, unknown between
  // (and where no beam reached). grid.png is trinary, so grid.yaml keeps map_server's own
  // thresholds (0.65 / 0.196) whatever these are.
  double occupied_probability = 0.65;
  double free_probability = 0.196;
  // Returns farther than this are cast as free space up to this range, without a hit (far
  // returns are sparse and their bearing error grows with range).
  double max_range_m = 25.0;
  // Beams without a return are free up to this range (0: skipped). Open space ahead gives none
  // (a drive aisle, the street): skipped, the robot's own path stays unknown. Windows give none
  // too: at 8 m freiburg-079's grid grew spikes of free space beyond its outer walls and lost
  // 30 % of its occupied cells, at 4 m 15 %.
  double no_return_free_m = 4.0;
  // From a log, a scan is cast when the robot moved at least scan_every_m or turned at least
  // scan_every_rad since the last scan cast (the first is): consecutive scans of a slow drive
  // see the same cells, and casting each of them took 10 % of a run on the 20,000-scan garage.
  double scan_every_m = 0.25;
  double scan_every_rad = 0.1;
  // Occupied cells inside a map vehicle's box grown by this on every side become unknown: cars
  // are not static structure (their outline's returns lie on the box, within the noise).
  double vehicle_margin_m = 0.15;

  template <class V>
  void visit(V& v) {
    v("enabled", enabled,
      FieldSpec{0, 1, "", "run writes the occupancy grid grid.png + grid.yaml"});
    v("resolution_m", resolution_m, FieldSpec{0.01, 2.0, "m", "occupancy grid cell size"});
    v("hit_log_odds", hit_log_odds,
      FieldSpec{0.01, 10.0, "", "log-odds added in the cell of a beam's return"});
    v("miss_log_odds", miss_log_odds,
      FieldSpec{0.0, 10.0, "", "log-odds subtracted in the cells a beam crosses"});
    v("max_log_odds", max_log_odds,
      FieldSpec{0.1, 30.0, "", "a cell's log-odds are clamped to +- this"});
    v("occupied_probability", occupied_probability,
      FieldSpec{0.51, 0.99, "", "a cell above this probability is occupied"});
    v("free_probability", free_probability,
      FieldSpec{0.0, 0.49, "", "a cell below this probability is free"});
    v("max_range_m", max_range_m,
      FieldSpec{0.5, 200.0, "m", "farther returns: free up to this range, no hit"});
    v("no_return_free_m", no_return_free_m,
      FieldSpec{0.0, 200.0, "m", "beams without a return: free up to this range (0: skipped)"});
    v("scan_every_m", scan_every_m,
      FieldSpec{0.0, 100.0, "m", "from a log, cast a scan after this much travel (0: every scan)"});
    v("scan_every_rad", scan_every_rad,
      FieldSpec{0.0, 6.3, "rad", "... or after this much turning"});
    v("vehicle_margin_m", vehicle_margin_m,
      FieldSpec{0.0, 2.0, "m", "occupied cells within this of a map vehicle become unknown"});
  }
};

}  // namespace parkmap
