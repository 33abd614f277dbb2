#pragma once
// The exports of a map diff (core/revisit/map_diff.h), world frame of the two maps (metres,
// radians), each written atomically (core/io/atomic_file.h; IoError naming the path):
// - changes.csv: header kChangesCsvHeader, one row per MapDiff::changes entry in its order;
//   change is unchanged|moved|left|arrived|unobserved; id_a / id_b the map vehicle ids, empty
//   where the vehicle is not in that map; x_m, y_m, theta_rad the MapChange pose (B's where B
//   has the vehicle, else A's); confidence in [0, 1] (map_diff.h).
// - changes.geojson: a FeatureCollection in local metres ("parkmap_frame" says so, as
//   map.geojson does), one Polygon per change (the vehicle's box) with properties change, id_a,
//   id_b (null when absent), x_m, y_m, theta_rad, confidence; "counts" per change kind.
// - changes.svg: the boxes top-down, y up, coloured by change (left red, arrived green, moved
//   amber, unchanged grey, unobserved light grey dashed), one <g id="change-K"> per row K, a
//   legend with the counts.
#include <nlohmann/json.hpp>
#include <string>

#include "core/revisit/map_diff.h"

namespace parkmap {

inline constexpr const char* kChangesCsvHeader = "change,id_a,id_b,x_m,y_m,theta_rad,confidence";

std::string changes_to_csv(const MapDiff& diff);
nlohmann::ordered_json changes_to_geojson(const MapDiff& diff);
std::string changes_to_svg(const MapDiff& diff, double px_per_m = 20.0);

// "unchanged=N moved=N left=N arrived=N unobserved=N".
std::string change_counts(const MapDiff& diff);

// Writes DIR/changes.csv, changes.geojson and changes.svg; returns their paths in that order.
std::vector<std::string> export_changes(const std::string& dir, const MapDiff& diff);

}  // namespace parkmap
