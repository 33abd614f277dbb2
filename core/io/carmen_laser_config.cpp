#include "core/io/carmen_laser_config.h"

#include <cmath>
#include <numbers>

#include "core/io/text_fields.h"

namespace parkmap {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

bool CarmenLaserConfig::apply_param(std::string_view name, std::string_view value) {
  double v = 0.0;
  if (!parse_double(value, v)) return false;
  if (name == "laser_front_laser_fov" || name == "laser_frontlaser_fov") {
    // CARMEN writes degrees ("180"), some logs radians ("3.14159"): no real scanner has a
    // field of view below 2 pi degrees, so small values are radians.
    if (v <= 0.0) return false;
    fov_rad = v > 2.0 * std::numbers::pi + 1e-3 ? v * kDeg : v;
  } else if (name == "laser_front_laser_resolution" || name == "laser_frontlaser_resolution") {
    if (v <= 0.0) return false;
    resolution_rad = v * kDeg;
  } else if (name == "robot_front_laser_max" || name == "robot_frontlaser_max") {
    if (v <= 0.0) return false;
    max_range_m = v;
  } else if (name == "robot_frontlaser_offset") {
    sensor_in_robot = Pose2(v, sensor_in_robot.y, sensor_in_robot.theta);
  } else if (name == "robot_frontlaser_side_offset") {
    sensor_in_robot = Pose2(sensor_in_robot.x, v, sensor_in_robot.theta);
  } else if (name == "robot_frontlaser_angular_offset") {
    sensor_in_robot = Pose2(sensor_in_robot.x, sensor_in_robot.y, v);
  } else {
    return false;
  }
  return true;
}

double default_flaser_max_range_m(int beams) {
  if (beams == 181) return 32.75;
  if (beams == 360 || beams == 361) return 81.83;
  return 50.0;
}

BeamGeometry flaser_geometry(const CarmenLaserConfig& config, int beams) {
  BeamGeometry g;
  const double fov = config.fov_rad.value_or(std::numbers::pi);
  const double n = static_cast<double>(beams);
  double step = beams > 1 ? fov / (beams % 2 == 0 ? n : n - 1.0) : 0.0;
  if (config.resolution_rad && beams > 1) {
    const double res = *config.resolution_rad;
    const double span = res * (n - 1.0);
    if (span <= fov + 1e-9 && span >= fov - 2.0 * res - 1e-9) step = res;
  }
  g.angle_min_rad = -fov / 2.0;
  g.angle_increment_rad = step;
  g.max_range_m = config.max_range_m.value_or(default_flaser_max_range_m(beams));
  return g;
}

}  // namespace parkmap
