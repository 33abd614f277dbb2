#include "core/io/victoria_park_reader.h"

#include <cstdio>
#include <filesystem>
#include <limits>
#include <numbers>

#include "core/io/text_fields.h"
#include "core/io/zip_entry_source.h"

namespace parkmap {
namespace fs = std::filesystem;

namespace {

bool is_zip(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return false;
  char magic[4] = {};
  const size_t got = std::fread(magic, 1, 4, f);
  std::fclose(f);
  return got == 4 && magic[0] == 'P' && magic[1] == 'K' && magic[2] == 3 && magic[3] == 4;
}

std::string folder_of(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return path;
  return fs::path(path).parent_path().string();
}

}  // namespace

std::unique_ptr<ByteSource> open_victoria_park_file(const std::string& path,
                                                    const std::string& file) {
  if (is_zip(path)) return open_zip_entry(path, file);
  const fs::path p = fs::path(folder_of(path)) / file;
  std::error_code ec;
  if (!fs::exists(p, ec))
    throw IoError("cannot open " + p.string() + ": no such file (Victoria Park data set)");
  return open_file_bytes(p.string());
}

bool is_victoria_park(const std::string& path) {
  try {
    if (is_zip(path)) {
      bool laser = false, drs = false;
      for (const auto& n : zip_entry_names(path)) {
        const std::string base = fs::path(n).filename().string();
        laser = laser || base == "LASER.txt";
        drs = drs || base == "DRS.txt";
      }
      return laser && drs;
    }
    std::error_code ec;
    if (fs::is_directory(path, ec)) return fs::exists(fs::path(path) / "LASER.txt", ec);
    return fs::path(path).filename() == "LASER.txt";
  } catch (const std::exception&) {
    return false;
  }
}

VictoriaParkReader::VictoriaParkReader(const std::string& path, AckermannModel model)
    : name_(fs::path(path).filename().string()),
      laser_(open_victoria_park_file(path, "LASER.txt")),
      drs_(open_victoria_park_file(path, "DRS.txt")),
      odometry_(model),
      ranges_(kBeams) {}

std::optional<DrsSample> VictoriaParkReader::next_drs() {
  while (!drs_done_) {
    auto line = drs_.next();
    if (!line) {
      drs_done_ = true;
      break;
    }
    ++stats_.lines;
    split_fields(*line, f_);
    if (f_.empty()) continue;
    DrsSample s;
    if (f_.size() != 3 || !parse_double(f_[0], s.t_s) || !parse_double(f_[1], s.speed_mps) ||
        !parse_double(f_[2], s.steering_rad)) {
      stats_.skip(Diagnostic{drs_.name(), drs_.line_number(), -1,
                             "expected 't_s speed_mps steering_rad' (3 numbers), found " +
                                 std::to_string(f_.size()) + " fields"});
      continue;
    }
    ++drs_rows_;
    return s;
  }
  return std::nullopt;
}

void VictoriaParkReader::advance_odometry(double t_s) {
  if (!pending_ && !drs_done_) pending_ = next_drs();
  while (pending_ && pending_->t_s <= t_s) {
    odometry_.add(*pending_);
    pending_ = next_drs();
  }
}

bool VictoriaParkReader::read_record(ScanRecord& rec) {
  // One record = 362 fields. A bad number spoils only its record; the framing by count holds.
  auto first = laser_.next();
  if (!first) return false;
  const int64_t at = laser_.offset();
  std::string problem;
  double t = 0.0;
  if (!parse_double(*first, t))
    problem = "time is '" + std::string(first->substr(0, 40)) + "', expected seconds";
  for (int i = 0; i < kBeams; ++i) {
    auto tok = laser_.next();
    if (!tok) {
      stats_.skip(
          Diagnostic{laser_.name(), 0, at,
                     "record ends after " + std::to_string(i) + " of 361 ranges (truncated file)"});
      return false;
    }
    double r = 0.0;
    if (!parse_double(*tok, r) && problem.empty()) {
      problem = "range " + std::to_string(i) + " is '" + std::string(tok->substr(0, 40)) +
                "', expected metres";
    }
    ranges_[static_cast<size_t>(i)] = static_cast<float>(r);
  }
  if (!problem.empty()) {
    stats_.skip(Diagnostic{laser_.name(), 0, at, "record of 362 numbers: " + problem});
    rec.scan.ranges_m.clear();
    return true;
  }
  LaserScan& scan = rec.scan;
  scan.ranges_m = ranges_;
  scan.angle_min_rad = -std::numbers::pi / 2.0;
  scan.angle_increment_rad = std::numbers::pi / 360.0;
  scan.max_range_m = kMaxRangeM;
  scan.mark_valid_by_range();
  scan.sensor_in_robot = odometry_.model().sensor_in_robot();
  scan.t_s = clock_.stamp(t, stats_);
  advance_odometry(scan.t_s);
  rec.odometry = odometry_.at(scan.t_s);
  return true;
}

std::optional<ScanRecord> VictoriaParkReader::next() {
  ScanRecord rec;
  while (read_record(rec)) {
    if (rec.scan.ranges_m.empty()) continue;  // skipped record
    ++stats_.records;
    return rec;
  }
  // Integrate the DRS rows after the last scan too, so drs_rows() counts the whole file.
  advance_odometry(std::numeric_limits<double>::infinity());
  return std::nullopt;
}

}  // namespace parkmap
