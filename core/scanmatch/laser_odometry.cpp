#include "core/scanmatch/laser_odometry.h"

namespace parkmap {

LaserOdometry::LaserOdometry(const ScanMatchOptions& options)
    : matcher_(options), submap_(options) {}

void LaserOdometry::reset() {
  submap_.clear();
  rejections_ = 0;
}

ScanMatchResult LaserOdometry::add_scan(const LaserScan& scan, const Pose2& predicted_pose) {
  return add_points(extract_scan_points(scan, matcher_.options()), predicted_pose);
}

ScanMatchResult LaserOdometry::add_points(const ScanPoints& points, const Pose2& predicted_pose) {
  return add_points(points, predicted_pose, nullptr);
}

ScanMatchResult LaserOdometry::add_points(const ScanPoints& points, const Pose2& predicted_pose,
                                          const std::function<bool(ScanMatchResult&)>& place) {
  ScanMatchResult r = matcher_.match(points, predicted_pose, submap_);
  switch (r.status) {
    case ScanMatchStatus::kAccepted:
    case ScanMatchStatus::kDegenerate:
      if (!place || place(r)) submap_.insert(points, r.pose);
      rejections_ = 0;
      break;
    case ScanMatchStatus::kEmptySubmap:
      submap_.insert(points, predicted_pose);
      break;
    case ScanMatchStatus::kLowScore:
      r.pose = predicted_pose;
      if (++rejections_ >= matcher_.options().max_consecutive_rejections) {
        submap_.clear();
        submap_.insert(points, predicted_pose);
        rejections_ = 0;
      }
      break;
    case ScanMatchStatus::kTooFewPoints:
      break;
  }
  return r;
}

}  // namespace parkmap
