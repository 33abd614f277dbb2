#include "core/io/carmen_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "core/io/diagnostic.h"

namespace parkmap {
namespace {

bool has_space(const std::string& s) {
  for (char c : s) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') return true;
  }
  return false;
}

// Fixed precision keeps logs diffable and round-trips to well below sensor noise:
// 1 mm for ranges, 1 um / 1 urad for poses, 1 us for time.
void put(std::ostream& out, double v, const char* fmt) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  out << ' ' << buf;
}

}  // namespace

CarmenWriter::CarmenWriter(std::ostream& out, std::string hostname)
    : out_(out), host_(std::move(hostname)) {
  if (host_.empty() || has_space(host_))
    throw std::invalid_argument("CARMEN hostname must be one word");
}

void CarmenWriter::comment(const std::string& text) {
  std::istringstream lines(text);
  std::string line;
  bool any = false;
  while (std::getline(lines, line)) {
    out_ << "# " << line << '\n';
    any = true;
  }
  if (!any) out_ << "#\n";
}

void CarmenWriter::param(const std::string& name, const std::string& value) {
  if (name.empty() || value.empty() || has_space(name) || has_space(value)) {
    throw std::invalid_argument("CARMEN PARAM name and value must be single words: '" + name +
                                "' = '" + value + "'");
  }
  out_ << "PARAM " << name << ' ' << value << " 0 " << host_ << " 0\n";
}

void CarmenWriter::param(const std::string& name, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", value);
  param(name, std::string(buf));
}

void CarmenWriter::write(const ScanRecord& record) {
  const LaserScan& scan = record.scan;
  if (scan.ranges_m.empty()) throw std::invalid_argument("CarmenWriter: scan without beams");
  const Odometry odo = record.odometry.value_or(Odometry{scan.t_s, Pose2{}});
  // Velocities from the previous record: forward speed along the previous heading and turn rate.
  double tv = 0.0, rv = 0.0;
  if (last_odometry_) {
    const double dt = odo.t_s - last_odometry_->t_s;
    if (dt > 0.0) {
      const Pose2 d = odo.delta_from(*last_odometry_);
      tv = d.x / dt;
      rv = d.theta / dt;
    }
  }
  last_odometry_ = odo;
  write_odom(odo.pose, tv, rv, scan.t_s);
  write_laser(scan, odo.pose, tv, rv);
}

void CarmenWriter::write_odom(const Pose2& pose, double tv, double rv, double t_s) {
  out_ << "ODOM";
  put(out_, pose.x, "%.6f");
  put(out_, pose.y, "%.6f");
  put(out_, pose.theta, "%.6f");
  put(out_, tv, "%.6f");
  put(out_, rv, "%.6f");
  out_ << " 0";  // acceleration: not known
  put(out_, t_s, "%.6f");
  out_ << ' ' << host_;
  put(out_, t_s, "%.6f");
  out_ << '\n';
}

void CarmenWriter::write_laser(const LaserScan& scan, const Pose2& robot, double tv, double rv) {
  const Pose2 laser = robot * scan.sensor_in_robot;
  const size_t n = scan.ranges_m.size();
  // laser_type 0 (SICK LMS), accuracy 0.01 m, remission_mode 0 (none).
  out_ << "ROBOTLASER1 0";
  put(out_, scan.angle_min_rad, "%.9f");
  put(out_, scan.field_of_view_rad(), "%.9f");
  put(out_, scan.angle_increment_rad, "%.9f");
  put(out_, scan.max_range_m, "%.3f");
  out_ << " 0.01 0 " << n;
  for (size_t i = 0; i < n; ++i) {
    const bool ok = i < scan.valid.size() ? scan.valid[i] != 0 : std::isfinite(scan.ranges_m[i]);
    double r = ok ? static_cast<double>(scan.ranges_m[i]) : scan.max_range_m;
    // A return below max range must read back as one: keep it below max after rounding to mm.
    if (ok && r < scan.max_range_m) r = std::min(r, scan.max_range_m - 0.001);
    put(out_, r, "%.3f");
  }
  out_ << " 0";  // no remissions
  put(out_, laser.x, "%.6f");
  put(out_, laser.y, "%.6f");
  put(out_, laser.theta, "%.6f");
  put(out_, robot.x, "%.6f");
  put(out_, robot.y, "%.6f");
  put(out_, robot.theta, "%.6f");
  put(out_, tv, "%.6f");
  put(out_, rv, "%.6f");
  out_ << " 0 0 0";  // forward/side safety distances and turn axis: unused
  put(out_, scan.t_s, "%.6f");
  out_ << ' ' << host_;
  put(out_, scan.t_s, "%.6f");
  out_ << '\n';
}

void CarmenWriter::check(const std::string& what) const {
  if (!out_) throw IoError("cannot write CARMEN log " + what);
}

}  // namespace parkmap
