#pragma once
// Geometry of CARMEN FLASER scans. A FLASER line carries only its ranges; the bearings and the
// max range come from PARAM lines seen earlier in the log, or from the rule below.
#include <optional>
#include <string_view>

#include "core/geometry/pose2.h"

namespace parkmap {

struct CarmenLaserConfig {
  std::optional<double> fov_rad;         // laser_front_laser_fov (degrees, or radians if <= 2 pi)
  std::optional<double> resolution_rad;  // laser_front_laser_resolution (degrees)
  std::optional<double> max_range_m;     // robot_front_laser_max (metres)
  Pose2 sensor_in_robot;                 // robot_frontlaser_offset (+ side / angular offsets)

  // Applies one PARAM line; returns false when `name` is not one of the parameters above or
  // `value` is not a number (such PARAMs are kept by the reader but do not change geometry).
  bool apply_param(std::string_view name, std::string_view value);
};

struct BeamGeometry {
  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;
  double max_range_m = 0.0;
};

// The FLASER geometry rule (GMapping's CARMEN convention, extended by PARAMs):
// - field of view: the PARAM, else 180 deg; the scan is centred: first beam at -fov/2.
// - bearing step: the resolution PARAM when it spans the field of view to within one step
//   (res * (n - 1) in [fov - 2 res, fov]); otherwise fov / n for an even beam count and
//   fov / (n - 1) for an odd one. SICK LMS scans have 181 / 361 beams covering the fov end to end;
//   loggers that drop the last beam write 180 / 360 (first at -90 deg, last at +89 / +89.5 deg).
// - max range: the PARAM, else default_flaser_max_range_m(n). Ranges >= max range are no return.
// `beams` must be > 0.
BeamGeometry flaser_geometry(const CarmenLaserConfig& config, int beams);

// Default max range by beam count, for logs without a max-range PARAM. Each value sits just
// below the no-return readings of the logs of that kind:
// - 181 beams (LMS 1 deg mode logged in millimetres, e.g. Orebro): 32.75 m; 32.759..32.767 m
//   are the LMS 15-bit no-return/error codes.
// - 360 / 361 beams (LMS 0.5 deg, centimetres): 81.83 m; 81.83..81.91 m are the 13-bit codes.
// - otherwise (180-beam CARMEN logs): 50 m, CARMEN's laser max (values >= 50 m are no return,
//   e.g. Aces writes 50, FHW 51.05, Intel 81.83).
double default_flaser_max_range_m(int beams);

}  // namespace parkmap
