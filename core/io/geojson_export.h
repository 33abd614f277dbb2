#pragma once
// map.geojson: a GeoJSON (RFC 7946) FeatureCollection of the map, loadable by QGIS.
// - one Polygon Feature per vehicle (its rectangle; exterior ring counter-clockwise and closed,
//   RFC 7946 3.1.6), "id" = the vehicle id, properties: kind "vehicle", id, x_m, y_m,
//   theta_rad (local frame), length_m, width_m, support, observations, first_seen_s,
//   last_seen_s, sigma_x_m, sigma_y_m, sigma_theta_rad (square roots of the covariance
//   diagonal) and, in WGS84, axis_bearing_deg (compass bearing of the long axis in [0, 180));
// - one Point Feature per tree (point landmarks, issue 10), after the vehicles: its centre,
//   "id" = the tree id, properties: kind "tree", id, x_m, y_m (local frame), diameter_m,
//   observations, first_seen_s, last_seen_s, sigma_x_m, sigma_y_m;
// - one LineString Feature for the trajectory when it has >= 2 poses: properties kind
//   "trajectory", poses, t_start_s, t_end_s.
// With an origin (ExportOptions::origin) positions are [longitude, latitude] in WGS84 degrees
// (9 decimals, ~0.1 mm), as RFC 7946 requires. Without one they are [x, y] in metres of the
// local world frame (origin = pose of the first scan); RFC 7946 (section 4) allows other
// coordinate systems only by prior arrangement, so such a file says so in a foreign member
// "parkmap_frame" and GIS tools will read the metres as degrees. The collection also carries a
// "bbox" and a "name".
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/geometry/geodetic.h"
#include "core/mapping/vehicle_map.h"

namespace parkmap {

nlohmann::ordered_json map_to_geojson(const VehicleMap& map,
                                      const std::optional<GeoOrigin>& origin = std::nullopt);
// Atomic file write (core/io/atomic_file.h); throws IoError naming the path on failure.
void export_geojson(const std::string& path, const VehicleMap& map,
                    const std::optional<GeoOrigin>& origin = std::nullopt);

}  // namespace parkmap
