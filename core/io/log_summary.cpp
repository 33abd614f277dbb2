#include "core/io/log_summary.h"

#include <cmath>
#include <numbers>

namespace parkmap {

LogSummary summarize_log(ScanSource& source, const std::string& format) {
  constexpr double kToDeg = 180.0 / std::numbers::pi;
  LogSummary s;
  s.name = source.name();
  s.format = format;
  s.landmarks = source.suggested_landmarks();
  while (auto rec = source.next()) {
    const LaserScan& scan = rec->scan;
    if (s.scans == 0) s.first_t_s = scan.t_s;
    s.last_t_s = scan.t_s;
    ++s.scans;
    s.beams.add(scan.size());
    // The field of view is the span from the first to the last beam.
    s.field_of_view_deg.add(std::abs(scan.field_of_view_rad()) * kToDeg);
    s.angular_resolution_deg.add(std::abs(scan.angle_increment_rad) * kToDeg);
    s.max_range_m.add(scan.max_range_m);
    if (rec->odometry) ++s.scans_with_odometry;
    if (rec->reference) ++s.scans_with_reference;
  }
  s.stats = source.stats();
  return s;
}

const char* landmark_kind_name(LandmarkKind kind) {
  return kind == LandmarkKind::kTrees ? "trees" : "vehicles";
}

}  // namespace parkmap
