#pragma once
// vehicles.csv: one row per map vehicle, world frame (origin = pose of the first scan).
//
// Header (fixed; columns in this order):
//   id,x_m,y_m,theta_rad,length_m,width_m,support,observations,first_seen_s,last_seen_s,
//   cov_xx_m2,cov_xy_m2,cov_xtheta_m_rad,cov_yy_m2,cov_ytheta_m_rad,cov_thetatheta_rad2
// id: the map vehicle id; x_m, y_m: centre; theta_rad: long-axis direction in (-pi/2, pi/2];
// length_m, width_m: box size; support: best vehicle support seen (paper eq. 1, normalised to
// [0, 1]); observations: number of scans that matched it; first/last_seen_s: log times; cov_*:
// the upper triangle of the 3x3 pose covariance over (x, y, theta). Numbers are written in the
// shortest form that reads back to the same double; "." is the decimal point, no quoting.
#include <iosfwd>
#include <string>

#include "core/mapping/vehicle_map.h"

namespace parkmap {

inline constexpr const char* kVehiclesCsvHeader =
    "id,x_m,y_m,theta_rad,length_m,width_m,support,observations,first_seen_s,last_seen_s,"
    "cov_xx_m2,cov_xy_m2,cov_xtheta_m_rad,cov_yy_m2,cov_ytheta_m_rad,cov_thetatheta_rad2";

// Writes the header line and one line per vehicle.
void write_vehicles_csv(std::ostream& out, const VehicleMap& map);
// Atomic file write (core/io/atomic_file.h); throws IoError naming the path on failure.
void export_vehicles_csv(const std::string& path, const VehicleMap& map);

}  // namespace parkmap
