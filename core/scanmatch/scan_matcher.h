#pragma once
// Scan-to-submap matching: correlative search over a window around the initial guess (Olson
// 2009), then point-to-line refinement (Censi 2008), then acceptance by score and degeneracy.
#include "core/scan/laser_scan.h"
#include "core/scanmatch/local_submap.h"
#include "core/scanmatch/scan_match_options.h"
#include "core/scanmatch/scan_match_result.h"
#include "core/scanmatch/scan_points.h"

namespace parkmap {

// The covariance of match.motion_from(from) to use as a factor or a motion: the matcher's counts
// every point as independent, which points matched against a submap of the same sensor's scans
// are not, so it is scaled by options.covariance_scale and floored by
// options.motion_sigma_floor_* (one match never pins a motion exactly).
Eigen::Matrix3d match_motion_covariance(const ScanMatchResult& match, const Pose2& from,
                                        const ScanMatchOptions& options);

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
