#pragma once
// The CSV exports of a map, world frame (origin = pose of the first scan). Numbers are written
// in the shortest form that reads back to the same double; "." is the decimal point, no quoting.
//
// vehicles.csv: one row per map vehicle. Header (fixed; columns in this order):
//   id,x_m,y_m,theta_rad,length_m,width_m,support,observations,first_seen_s,last_seen_s,
//   cov_xx_m2,cov_xy_m2,cov_xtheta_m_rad,cov_yy_m2,cov_ytheta_m_rad,cov_thetatheta_rad2
// id: the map vehicle id; x_m, y_m: centre; theta_rad: long-axis direction in (-pi/2, pi/2];
// length_m, width_m: box size; support: best vehicle support seen (paper eq. 1, normalised to
// [0, 1]); observations: number of scans that matched it; first/last_seen_s: log times; cov_*:
// the upper triangle of the 3x3 pose covariance over (x, y, theta).
//
// trees.csv (point landmarks, issue 10): one row per map tree. Header (fixed; in this order):
//   id,x_m,y_m,diameter_m,sigma_x_m,sigma_y_m,observations,first_seen_s,last_seen_s
// id: the map tree id; x_m, y_m: trunk centre; diameter_m: largest fitted diameter seen;
// sigma_x_m, sigma_y_m: square roots of the diagonal of the 2x2 position covariance (the full
// matrix is in map.json); observations: number of scans that matched it; first/last_seen_s: log
// times.
#include <iosfwd>
#include <string>
#include <vector>

#include "core/mapping/vehicle_map.h"

namespace parkmap {

inline constexpr const char* kVehiclesCsvHeader =
    "id,x_m,y_m,theta_rad,length_m,width_m,support,observations,first_seen_s,last_seen_s,"
    "cov_xx_m2,cov_xy_m2,cov_xtheta_m_rad,cov_yy_m2,cov_ytheta_m_rad,cov_thetatheta_rad2,"
    "length_std_m,width_std_m,class";
inline constexpr const char* kTreesCsvHeader =
    "id,x_m,y_m,diameter_m,sigma_x_m,sigma_y_m,observations,first_seen_s,last_seen_s";
inline constexpr const char* kTreesCsvName = "trees.csv";

// Writes the header line and one line per vehicle.
void write_vehicles_csv(std::ostream& out, const VehicleMap& map);
// Atomic file write (core/io/atomic_file.h); throws IoError naming the path on failure.
void export_vehicles_csv(const std::string& path, const VehicleMap& map);

// Writes the header line and one line per tree.
void write_trees_csv(std::ostream& out, const VehicleMap& map);
// Atomic file write; throws IoError naming the path on failure.
void export_trees_csv(const std::string& path, const VehicleMap& map);

// The "csv" format of `parkmap export` and the studio: vehicles.csv at vehicles_path (always,
// as before trees existed) and, when the map has trees, trees.csv in the same folder. Returns
// the paths written, in that order; throws IoError naming the path of the first failure.
std::vector<std::string> export_map_csv(const std::string& vehicles_path, const VehicleMap& map);

}  // namespace parkmap
