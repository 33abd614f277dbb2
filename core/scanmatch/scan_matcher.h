#pragma once
// Scan-to-submap matching: correlative search over a window around the initial guess (Olson
// 2009), then point-to-line refinement (Censi 2008), then acceptance by score and degeneracy.
#include "core/scan/laser_scan.h"
#include "core/scanmatch/local_submap.h"
#include "core/scanmatch/scan_match_options.h"
#include "core/scanmatch/scan_match_result.h"
#include "core/scanmatch/scan_points.h"

namespace parkmap {

class ScanMatcher {
 public:
  explicit ScanMatcher(const ScanMatchOptions& options) : options_(options) {}

  // Matches `scan` (its own sensor frame, mounted at scan.sensor_in_robot) against `submap`,
  // starting from `initial_guess`, the robot pose in the submap's (world) frame. Never throws on
  // bad input: empty, all-max-range or too-far scans give kTooFewPoints, an empty submap
  // kEmptySubmap, both with the guess as pose. A degenerate or low-scoring match still reports
  // its refined pose and covariance. Const and reentrant: one matcher may serve several threads
  // on a submap nobody writes to.
  ScanMatchResult match(const LaserScan& scan, const Pose2& initial_guess,
                        const LocalSubmap& submap) const;
  // The same from points already extracted (extract_scan_points), to share them with an insert.
  ScanMatchResult match(const ScanPoints& points, const Pose2& initial_guess,
                        const LocalSubmap& submap) const;

  const ScanMatchOptions& options() const { return options_; }

 private:
  ScanMatchOptions options_;
};

}  // namespace parkmap
