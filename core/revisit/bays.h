#pragma once
// The bays of a car park from one or more maps of it in one frame (issue 20 part 3): the
// vehicles of every map, one place per spot (vehicles of different maps within
// same_place_m / same_place_angle_rad are one place), grouped into rows (bay_rows.h). Bays:
// every bay a place stands in, and the bays the row's pitch puts in a gap between two places
// (bay_options.h gap rules), never beyond a row's outermost places: no bay is invented where no
// vehicle was seen in line. State, for the last map given (the current visit):
//   occupied  the last map has a vehicle in the bay (a row member, or any vehicle whose centre
//             lies in the bay's box);
//   free      not occupied and, when the last map has a grid, its footprint seen free there
//             (grid_coverage.h); without that grid, lying between two bays the last map has a
//             vehicle in;
//   unknown   a bay some map had a vehicle in that is neither.
// A gap bay no map had a vehicle in and that is neither is left out (counted in `unseen`). A
// vehicle with no aligned neighbour in any map is no evidence of a bay (it may stand anywhere): it
// gets none and is counted in `lone`. World frame, metres, radians.
#include <string>
#include <vector>

#include "core/geometry/oriented_box.h"
#include "core/grid/grid_map.h"
#include "core/mapping/vehicle_map.h"
#include "core/revisit/bay_options.h"

namespace parkmap {

enum class BayState { kOccupied, kFree, kUnknown };

struct Bay {
  // Centre on the row's line at the bay's pitch position, axis the row's mean axis; length the
  // vehicle model's and width the pitch x sin(angle) (a parallel bay: a pitch long, the model's
  // width wide).
  OrientedBox box;
  int row = 0;    // index in BayLayout::rows
  int index = 0;  // bay index within the row
  BayState state = BayState::kUnknown;
  int vehicle_id = -1;  // the last map's vehicle in the bay, -1 when none
};

struct BayRow {
  double pitch_m = 0.0;
  double axis_rad = 0.0;
  int occupied = 0, free = 0, unknown = 0;
};

struct BayLayout {
  std::vector<BayRow> rows;
  std::vector<Bay> bays;  // row by row, in bay order
  int unseen = 0;         // gap bays left out (never occupied, not seen free)
  int lone = 0;           // places without an aligned neighbour: no bay
};

// `grids[i]` is map i's grid or null (grids may be shorter than maps: missing ones null).
// `whats[i]` names map i in errors (may be shorter: "map N"). Throws InputError when no map has
// a vehicle, or when a map's grid and the last map's grid disagree (StructureCheckOptions).
BayLayout infer_bays(const std::vector<VehicleMap>& maps, const std::vector<const GridMap*>& grids,
                     const BayOptions& options, const std::vector<std::string>& whats);

}  // namespace parkmap
