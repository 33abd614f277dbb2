#include "core/io/carmen_reader.h"

#include <filesystem>

#include "core/io/text_fields.h"

namespace parkmap {
namespace {

// Parses fields [first, first + count) as doubles into out[0..count).
bool numbers(const std::vector<std::string_view>& f, size_t first, size_t count, double* out) {
  for (size_t i = 0; i < count; ++i) {
    if (!parse_double(f[first + i], out[i])) return false;
  }
  return true;
}

// The field for a message, binary bytes shown as '?'.
std::string quote(std::string_view s) {
  constexpr size_t kMax = 40;
  std::string out = "'";
  for (const char c : s.substr(0, kMax)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
  return out + (s.size() > kMax ? "...'" : "'");
}

// CARMEN message names are upper-case words (ODOM, RAWLASER1, ROBOTLASER1, GPSNMEA, ...);
// anything else on a line is not a message at all (binary garbage, a broken line).
bool is_message_name(std::string_view w) {
  if (w.empty() || w.front() < 'A' || w.front() > 'Z') return false;
  for (const char c : w) {
    if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return true;
}

}  // namespace

CarmenReader::CarmenReader(const std::string& path) : lines_(path) {}
CarmenReader::CarmenReader(std::unique_ptr<ByteSource> source) : lines_(std::move(source)) {}

std::string CarmenReader::name() const {
  return std::filesystem::path(lines_.name()).filename().string();
}

bool CarmenReader::bad(const std::string& what) {
  stats_.skip(Diagnostic{lines_.name(), lines_.line_number(), -1, what});
  return false;
}

std::optional<ScanRecord> CarmenReader::next() {
  while (auto line = lines_.next()) {
    ++stats_.lines;
    split_fields(*line, f_);
    if (f_.empty() || f_[0].front() == '#') continue;
    const std::string_view type = f_[0];
    ScanRecord rec;
    if (type == "FLASER") {
      if (!parse_flaser(rec)) continue;
    } else if (type == "ROBOTLASER1") {
      if (!parse_robotlaser1(rec)) continue;
    } else if (type == "ODOM") {
      if (check_odom()) ++odom_lines_;
      continue;
    } else if (type == "PARAM") {
      apply_param();
      continue;
    } else if (!is_message_name(type)) {
      bad("expected a CARMEN message (ODOM, FLASER, ROBOTLASER1, PARAM, ...), found " +
          quote(type));
      continue;
    } else {
      ++stats_.ignored;
      continue;
    }
    ++stats_.records;
    return rec;
  }
  return std::nullopt;
}

bool CarmenReader::ranges(size_t first, long n, double max_range_m, LaserScan& scan) {
  scan.ranges_m.resize(static_cast<size_t>(n));
  for (long i = 0; i < n; ++i) {
    double r = 0.0;
    if (!parse_double(f_[first + static_cast<size_t>(i)], r)) {
      return bad("range " + std::to_string(i + 1) + " of " + std::to_string(n) + " is " +
                 quote(f_[first + static_cast<size_t>(i)]) + ", expected a number (metres)");
    }
    scan.ranges_m[static_cast<size_t>(i)] = static_cast<float>(r);
  }
  scan.max_range_m = max_range_m;
  scan.mark_valid_by_range();
  return true;
}

bool CarmenReader::parse_flaser(ScanRecord& rec) {
  long n = 0;
  if (f_.size() < 2 || !parse_int(f_[1], n) || n < 1 || n > kMaxBeams) {
    return bad("FLASER: expected the beam count (1.." + std::to_string(kMaxBeams) +
               ") after FLASER, found " + (f_.size() < 2 ? std::string("nothing") : quote(f_[1])));
  }
  const size_t want = static_cast<size_t>(n) + 11;
  if (f_.size() != want) {
    return bad("FLASER with " + std::to_string(n) + " beams: expected " + std::to_string(want) +
               " fields (n ranges, laser x y theta, odom x y theta, timestamp, host, logger "
               "timestamp), found " +
               std::to_string(f_.size()));
  }
  const BeamGeometry g = flaser_geometry(laser_, static_cast<int>(n));
  LaserScan& scan = rec.scan;
  if (!ranges(2, n, g.max_range_m, scan)) return false;
  double v[7];
  const size_t p = 2 + static_cast<size_t>(n);
  if (!numbers(f_, p, 6, v))
    return bad("FLASER: expected laser pose and odometry pose (6 numbers) after the ranges");
  if (!parse_double(f_[p + 6], v[6]))
    return bad("FLASER: timestamp is " + quote(f_[p + 6]) + ", expected seconds");
  scan.angle_min_rad = g.angle_min_rad;
  scan.angle_increment_rad = g.angle_increment_rad;
  scan.sensor_in_robot = laser_.sensor_in_robot;
  scan.t_s = clock_.stamp(v[6], stats_);
  rec.odometry = Odometry{scan.t_s, Pose2(v[3], v[4], v[5])};
  rec.reference = Pose2(v[0], v[1], v[2]) * laser_.sensor_in_robot.inverse();
  return true;
}

bool CarmenReader::parse_robotlaser1(ScanRecord& rec) {
  // ROBOTLASER1 type start fov res max_range accuracy remission_mode n ranges... n_rem rem...
  //             laser x y theta, robot x y theta, tv rv fsafety ssafety turn_axis, ts host ts
  double head[6];
  long n = 0;
  if (f_.size() < 10 || !numbers(f_, 2, 5, head) || !parse_int(f_[8], n) || n < 1 ||
      n > kMaxBeams) {
    return bad(
        "ROBOTLASER1: expected laser type, start angle, fov, resolution, max range, accuracy, "
        "remission mode and the beam count (1.." +
        std::to_string(kMaxBeams) + ")");
  }
  const size_t rem_at = 9 + static_cast<size_t>(n);
  long n_rem = 0;
  if (f_.size() <= rem_at || !parse_int(f_[rem_at], n_rem) || n_rem < 0 || n_rem > kMaxBeams) {
    return bad("ROBOTLASER1 with " + std::to_string(n) +
               " beams: expected the remission count after " + "the ranges (field " +
               std::to_string(rem_at + 1) + ")");
  }
  const size_t want = static_cast<size_t>(n + n_rem) + 24;
  if (f_.size() != want) {
    return bad("ROBOTLASER1 with " + std::to_string(n) + " beams and " + std::to_string(n_rem) +
               " remissions: expected " + std::to_string(want) + " fields, found " +
               std::to_string(f_.size()));
  }
  const double start = head[0], res = head[2], max_range = head[3];
  if (res == 0.0 || max_range <= 0.0) {
    return bad("ROBOTLASER1: expected a non-zero angular resolution and a positive max range");
  }
  LaserScan& scan = rec.scan;
  if (!ranges(9, n, max_range, scan)) return false;
  const size_t p = rem_at + 1 + static_cast<size_t>(n_rem);
  double v[12];
  if (!numbers(f_, p, 11, v))
    return bad("ROBOTLASER1: expected laser pose, robot pose and velocities (11 numbers)");
  if (!parse_double(f_[p + 11], v[11]))
    return bad("ROBOTLASER1: timestamp is " + quote(f_[p + 11]) + ", expected seconds");
  const Pose2 laser(v[0], v[1], v[2]), robot(v[3], v[4], v[5]);
  scan.angle_min_rad = start;
  scan.angle_increment_rad = res;
  scan.sensor_in_robot = robot.between(laser);
  scan.t_s = clock_.stamp(v[11], stats_);
  rec.odometry = Odometry{scan.t_s, robot};
  return true;
}

bool CarmenReader::check_odom() {
  double v[7];
  if (f_.size() != 10 || !numbers(f_, 1, 7, v)) {
    return bad(
        "ODOM: expected 'ODOM x y theta tv rv accel timestamp host logger_timestamp' (10 fields, "
        "7 numbers), found " +
        std::to_string(f_.size()) + " fields");
  }
  return true;
}

void CarmenReader::apply_param() {
  if (f_.size() < 3) {
    bad("PARAM: expected 'PARAM name value ...'");
    return;
  }
  params_[std::string(f_[1])] = std::string(f_[2]);
  laser_.apply_param(f_[1], f_[2]);
}

}  // namespace parkmap
