#pragma once
// LMS 2xx variant: scan angle (100 or 180 deg) and angular resolution (1, 0.5, 0.25 deg; 0.25
// only with 100 deg), as set by command 0x3B. Beam 0 is at the scanner's right; in the sensor
// frame (x forward, y left) a 180 deg scan covers -90..+90 deg and a 100 deg scan -50..+50.
#include <optional>
#include <string>

#include "core/geometry/angle.h"

namespace parkmap::lms {

struct LmsVariant {
  int angle_deg = 180;
  int resolution_cdeg = 50;  // hundredths of a degree: 100, 50 or 25

  bool valid() const {
    if (angle_deg == 180) return resolution_cdeg == 100 || resolution_cdeg == 50;
    if (angle_deg == 100)
      return resolution_cdeg == 100 || resolution_cdeg == 50 || resolution_cdeg == 25;
    return false;
  }
  int beam_count() const { return angle_deg * 100 / resolution_cdeg + 1; }
  double resolution_rad() const { return deg2rad(resolution_cdeg / 100.0); }
  double angle_min_rad() const { return deg2rad(-angle_deg / 2.0); }
  // Full scans per second: the mirror turns at 75 Hz and an interlaced 0.5 (0.25) deg scan
  // needs 2 (4) turns.
  double scan_rate_hz() const { return 75.0 * resolution_cdeg / 100.0; }
  // Partial scans per full scan (1, 2 or 4), each at 1 deg spacing.
  int partials() const { return 100 / resolution_cdeg; }

  // "180x0.5" style, as on the command lines.
  std::string to_string() const;
  static std::optional<LmsVariant> parse(const std::string& text);

  bool operator==(const LmsVariant&) const = default;
};

}  // namespace parkmap::lms
