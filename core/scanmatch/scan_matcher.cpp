#include "core/scanmatch/scan_matcher.h"

#include "core/scanmatch/correlative_search.h"
#include "core/scanmatch/scan_refinement.h"

namespace parkmap {

Eigen::Matrix3d match_motion_covariance(const ScanMatchResult& match, const Pose2& from,
                                        const ScanMatchOptions& options) {
  Eigen::Matrix3d cov = options.covariance_scale * match.motion_covariance(from);
  const double fm = options.motion_sigma_floor_m * options.motion_sigma_floor_m;
  const double fr = options.motion_sigma_floor_rad * options.motion_sigma_floor_rad;
  cov += Eigen::Vector3d(fm, fm, fr).asDiagonal();
  return cov;
}

ScanMatchResult ScanMatcher::match(const LaserScan& scan, const Pose2& initial_guess,
                                   const LocalSubmap& submap) const {
  return match(extract_scan_points(scan, options_), initial_guess, submap);
}

ScanMatchResult ScanMatcher::match(const ScanPoints& points, const Pose2& initial_guess,
                                   const LocalSubmap& submap) const {
  const ScanMatchOptions& o = options_;
  ScanMatchResult out;
  out.initial_guess = initial_guess;
  out.pose = initial_guess;
  out.points = static_cast<int>(points.matched.size());
  const double sl = o.linear_search_window_m, sa = o.angular_search_window_rad;
  out.covariance = Eigen::Vector3d(sl * sl, sl * sl, sa * sa).asDiagonal();
  if (out.points < o.min_points) {
    out.status = ScanMatchStatus::kTooFewPoints;
    return out;
  }
  if (submap.empty()) {
    out.status = ScanMatchStatus::kEmptySubmap;
    return out;
  }
  const SearchResult found = correlative_search(submap.grid(), points.matched, initial_guess, o);
  const Refinement refined =
      refine_pose(submap.grid(), points.matched, found.pose, initial_guess, o);
  out.pose = refined.pose;
  out.covariance = refined.covariance;
  out.score = refined.score;
  out.search_score = found.score;
  out.min_translation_constraint = refined.min_translation_constraint;
  out.rotation_constraint = refined.rotation_constraint;
  if (refined.inliers < o.min_points) {
    // Too few points near any submap surface to trust, whatever their share.
    out.status = ScanMatchStatus::kLowScore;
  } else if (refined.min_translation_constraint < o.min_constraint) {
    out.status = ScanMatchStatus::kDegenerate;
    out.unconstrained_direction = refined.weakest_direction;
  } else if (refined.rotation_constraint < o.min_constraint) {
    out.status = ScanMatchStatus::kDegenerate;
  } else if (refined.score < o.min_score) {
    out.status = ScanMatchStatus::kLowScore;
  } else {
    out.status = ScanMatchStatus::kAccepted;
  }
  return out;
}

}  // namespace parkmap
