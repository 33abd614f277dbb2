#include "core/io/dpslam_reader.h"

#include <filesystem>

#include "core/io/carmen_laser_config.h"
#include "core/io/text_fields.h"

namespace parkmap {

DpslamReader::DpslamReader(const std::string& path) : lines_(path) {}
DpslamReader::DpslamReader(std::unique_ptr<ByteSource> source) : lines_(std::move(source)) {}

std::string DpslamReader::name() const {
  return std::filesystem::path(lines_.name()).filename().string();
}

void DpslamReader::bad(const std::string& what) {
  stats_.skip(Diagnostic{lines_.name(), lines_.line_number(), -1, what});
}

std::optional<ScanRecord> DpslamReader::next() {
  while (auto line = lines_.next()) {
    ++stats_.lines;
    split_fields(*line, f_);
    if (f_.empty() || f_[0].front() == '#') continue;
    if (f_[0] == "Odometry") {
      double v[3];
      if (f_.size() != 4 || !parse_double(f_[1], v[0]) || !parse_double(f_[2], v[1]) ||
          !parse_double(f_[3], v[2])) {
        bad("expected 'Odometry x y theta' (3 numbers), found " + std::to_string(f_.size() - 1) +
            " fields or a non-number");
        continue;
      }
      odometry_ = Pose2(v[0], v[1], v[2]);
      continue;
    }
    if (f_[0] == "Laser") {
      ScanRecord rec;
      if (!parse_laser(rec)) continue;
      ++stats_.records;
      return rec;
    }
    bad("unknown line type '" + std::string(f_[0].substr(0, 40)) +
        "', expected 'Odometry' or 'Laser'");
  }
  return std::nullopt;
}

bool DpslamReader::parse_laser(ScanRecord& rec) {
  long n = 0;
  if (f_.size() < 2 || !parse_int(f_[1], n) || n < 1 || n > kMaxBeams) {
    bad("expected 'Laser n r_0 .. r_n-1' with a beam count 1.." + std::to_string(kMaxBeams));
    return false;
  }
  if (f_.size() != static_cast<size_t>(n) + 2) {
    bad("Laser with " + std::to_string(n) + " beams: expected " + std::to_string(n) +
        " ranges, found " + std::to_string(f_.size() - 2));
    return false;
  }
  LaserScan& scan = rec.scan;
  scan.ranges_m.resize(static_cast<size_t>(n));
  for (long i = 0; i < n; ++i) {
    double r = 0.0;
    if (!parse_double(f_[static_cast<size_t>(i) + 2], r)) {
      bad("Laser: range " + std::to_string(i + 1) + " is not a number (metres expected)");
      return false;
    }
    scan.ranges_m[static_cast<size_t>(i)] = static_cast<float>(r);
  }
  const BeamGeometry g = flaser_geometry(CarmenLaserConfig{}, static_cast<int>(n));
  scan.angle_min_rad = g.angle_min_rad;
  scan.angle_increment_rad = g.angle_increment_rad;
  scan.max_range_m = kMaxRangeM;
  scan.mark_valid_by_range();
  scan.t_s = clock_.stamp(std::nullopt, stats_);
  if (odometry_) rec.odometry = Odometry{scan.t_s, *odometry_};
  return true;
}

}  // namespace parkmap
