#pragma once
// What every log source yields: a scan with the odometry and any reference pose at its time.
#include <optional>

#include "core/scan/laser_scan.h"
#include "core/scan/odometry.h"

namespace parkmap {

struct ScanRecord {
  LaserScan scan;
  std::optional<Odometry> odometry;  // dead-reckoned robot pose at scan.t_s, if the log has one
  std::optional<Pose2> reference;    // a reference robot pose (e.g. CARMEN "corrected" pose)
};

}  // namespace parkmap
