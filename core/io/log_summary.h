#pragma once
// What `parkmap info` reports about a log: read every record of a source once and summarise.
#include <cstdint>
#include <string>

#include "core/io/scan_source.h"

namespace parkmap {

// Smallest and largest value seen (both 0 when nothing was seen).
struct ValueRange {
  double min = 0.0;
  double max = 0.0;
  bool seen = false;
  void add(double v) {
    if (!seen || v < min) min = v;
    if (!seen || v > max) max = v;
    seen = true;
  }
  bool varies(double tolerance) const { return max - min > tolerance; }
};

struct LogSummary {
  std::string name;
  std::string format;
  int64_t scans = 0;
  ValueRange beams;
  ValueRange field_of_view_deg;
  ValueRange angular_resolution_deg;
  ValueRange max_range_m;
  double first_t_s = 0.0;
  double last_t_s = 0.0;
  int64_t scans_with_odometry = 0;
  int64_t scans_with_reference = 0;
  LandmarkKind landmarks = LandmarkKind::kVehicles;
  ReadStats stats;  // the source's counts after the last record

  double duration_s() const { return scans > 0 ? last_t_s - first_t_s : 0.0; }
};

// Reads `source` to its end. Throws what the source throws (InputError, IoError).
LogSummary summarize_log(ScanSource& source, const std::string& format);

const char* landmark_kind_name(LandmarkKind kind);

}  // namespace parkmap
