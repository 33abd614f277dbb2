#pragma once
// What changed between two visits of a car park (issue 20 part 2): the vehicles of map A (the
// earlier visit) and map B (the later one), both in one world frame, each classified as
//   unchanged  the same place in both: centre within unchanged_distance_m (after the local
//              drift between the maps, drift_radius_m, is taken off), axis within
//              unchanged_angle_rad;
//   moved      matched within the same bay (centre within same_bay_distance_m, axis within
//              moved_angle_rad) but displaced or turned beyond the unchanged tolerances;
//   left       a vehicle of A without a match whose place B's grid saw through (a clear view:
//              at least clear_view_fraction of its footprint free in B's grid) and around
//              which the two grids agree (StructureCheckOptions' local test);
//   arrived    a vehicle of B without a match whose place A's grid saw through;
//   unobserved a vehicle without a match whose place the other visit did not see clearly, or
//              any unmatched vehicle when the other visit has no grid.
// A map's grid (grid_coverage.h) is its record of what its run observed. The maps only carry
// the vehicle model's size, so a car replaced by another in the same bay reads as unchanged.
#include <string>
#include <vector>

#include "core/geometry/angle.h"
#include "core/geometry/pose2.h"
#include "core/grid/grid_map.h"
#include "core/mapping/vehicle_map.h"
#include "core/revisit/grid_coverage.h"

namespace parkmap {

enum class Change { kUnchanged, kMoved, kLeft, kArrived, kUnobserved };
inline constexpr int kChangeKinds = 5;
const char* change_name(Change c);  // "unchanged", "moved", "left", "arrived", "unobserved"

struct MapDiffOptions {
  double unchanged_distance_m = 0.5;
  double unchanged_angle_rad = deg2rad(10.0);
  // Half a bay pitch (2.5 m): a car one bay over is another car, not the same one moved.
  double same_bay_distance_m = 1.2;
  double moved_angle_rad = deg2rad(45.0);
  // A matched pair's offset is taken relative to the median offset of the other matched pairs
  // within this of it (at least two; 0: off): two runs drift apart by up to a metre over a
  // long drive, and a car moves against its neighbours, not with them.
  double drift_radius_m = 15.0;
  double clear_view_fraction = 0.5;  // of the footprint's cells free in the other grid
  // The footprint is the vehicle's box shrunk by this on each side: a neighbour's outline and
  // the map's pose error lie at its edge.
  double footprint_shrink_m = 0.3;
  StructureCheckOptions structure;  // the two grids' static structure (grid_coverage.h)
  // Without min_cells of structure compared, at least this many vehicles (or half the smaller
  // map's) must be unchanged before anything is called left or arrived.
  int min_unchanged = 3;
  // ... and at least this share of the smaller map's vehicles: two different car parks laid out
  // on the same pitch put a few cars on each other by chance (a garage and a surface lot of
  // 28 and 16 vehicles: 3 unchanged, 2 moved; two visits of the garage with half the cars
  // changed: 12 of 16 unchanged).
  double min_unchanged_share = 0.25;
};

struct MapChange {
  Change change = Change::kUnobserved;
  int id_a = -1, id_b = -1;  // map vehicle ids, -1 where the vehicle is not in that map
  // B's pose for a vehicle B has (unchanged, moved, arrived, its unobserved), else A's.
  Pose2 pose;
  double length_m = 0.0, width_m = 0.0;
  // unchanged / moved: min of the two vehicles' support; left / arrived: the free fraction of
  // the footprint in the other grid times the vehicle's support; unobserved: that free
  // fraction (0 without the other grid).
  double confidence = 0.0;
};

struct MapDiff {
  std::vector<MapChange> changes;  // A's vehicles in A's order, then B's unmatched in B's order
  bool grid_a = false, grid_b = false;
  StructureAgreement a_in_b, b_in_a;  // zero when a grid is missing
  int count(Change c) const;
};

// Compares the maps; grid_a / grid_b may be null (no grid: the other side's unmatched vehicles
// are all unobserved). Throws InputError naming what_a / what_b when a map has no vehicles (a
// tree map or an empty run), when the grids' static structure disagrees (another car park,
// another frame), or when with a grid nothing shows the maps share a car park and frame (too
// little structure compared and too few vehicles unchanged, min_unchanged): never a wrong
// `left`.
MapDiff diff_maps(const VehicleMap& a, const GridMap* grid_a, const VehicleMap& b,
                  const GridMap* grid_b, const MapDiffOptions& options, const std::string& what_a,
                  const std::string& what_b);

}  // namespace parkmap
