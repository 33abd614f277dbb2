#pragma once
// Streams a CARMEN text log: `#` comments, `PARAM` lines, and for every scan record an `ODOM`
// line followed by a `ROBOTLASER1` line (the format carmen_reader.h reads back).
//
//   ODOM x y theta tv rv accel timestamp hostname logger_timestamp
//   ROBOTLASER1 laser_type start_angle fov angular_res max_range accuracy remission_mode
//               n r_0..r_n-1 0 laser_x laser_y laser_theta robot_x robot_y robot_theta
//               tv rv forward_safety side_safety turn_axis timestamp hostname logger_timestamp
//
// Units: metres, radians, seconds. The robot pose is the record's odometry pose (zero when the
// record has none); the laser pose is that pose composed with scan.sensor_in_robot. Beams that
// are not valid are written as the scan's max range (CARMEN's "no return"); valid ranges below
// max range stay below it after rounding to 1 mm. tv and rv are finite differences of
// consecutive odometry poses. Not thread-safe.
#include <optional>
#include <ostream>
#include <string>

#include "core/io/scan_record.h"

namespace parkmap {

class CarmenWriter {
 public:
  // `out` must outlive the writer. `hostname` is written in the host column of every line.
  explicit CarmenWriter(std::ostream& out, std::string hostname = "parkmap");

  // One `# text` line per line of `text`.
  void comment(const std::string& text);
  // `PARAM name value 0 host 0`. Throws std::invalid_argument when name or value is empty or
  // contains whitespace (the format cannot represent it).
  void param(const std::string& name, const std::string& value);
  void param(const std::string& name, double value);
  // ODOM + ROBOTLASER1 for one record. Throws std::invalid_argument on an empty scan.
  void write(const ScanRecord& record);

  // Throws IoError naming `what` when the stream has failed (call after the last write).
  void check(const std::string& what) const;

 private:
  void write_odom(const Pose2& pose, double tv, double rv, double t_s);
  void write_laser(const LaserScan& scan, const Pose2& robot, double tv, double rv);

  std::ostream& out_;
  std::string host_;
  std::optional<Odometry> last_odometry_;
};

}  // namespace parkmap
