#pragma once
// The exports of inferred bays (core/revisit/bays.h), world frame of the maps (metres,
// radians), each written atomically (core/io/atomic_file.h; IoError naming the path):
// - bays.csv: header kBaysCsvHeader, one row per bay in BayLayout order; bay counts from 0
//   over all rows, row indexes BayLayout::rows; x_m, y_m, theta_rad, length_m, width_m the bay
//   box; occupied 1, 0 (free) or empty (unknown); vehicle_id the last map's vehicle in the
//   bay, empty when none.
// - bays.geojson: a FeatureCollection in local metres ("parkmap_frame" says so), one Polygon
//   per bay with properties bay, row, state ("occupied" | "free" | "unknown"), vehicle_id
//   (null when none), and per row its pitch and counts under "rows".
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/revisit/bays.h"

namespace parkmap {

inline constexpr const char* kBaysCsvHeader =
    "bay,row,x_m,y_m,theta_rad,length_m,width_m,occupied,vehicle_id";

const char* bay_state_name(BayState s);  // "occupied", "free", "unknown"
std::string bays_to_csv(const BayLayout& bays);
nlohmann::ordered_json bays_to_geojson(const BayLayout& bays);

// Writes DIR/bays.csv and bays.geojson; returns their paths in that order.
std::vector<std::string> export_bays(const std::string& dir, const BayLayout& bays);

}  // namespace parkmap
