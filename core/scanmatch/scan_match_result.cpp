#include "core/scanmatch/scan_match_result.h"

namespace parkmap {

const char* to_string(ScanMatchStatus status) {
  switch (status) {
    case ScanMatchStatus::kAccepted:
      return "accepted";
    case ScanMatchStatus::kTooFewPoints:
      return "too_few_points";
    case ScanMatchStatus::kEmptySubmap:
      return "empty_submap";
    case ScanMatchStatus::kLowScore:
      return "low_score";
    case ScanMatchStatus::kDegenerate:
      return "degenerate";
  }
  return "unknown";
}

Eigen::Matrix3d ScanMatchResult::motion_covariance(const Pose2& from) const {
  // motion = R(from)^T (t - t_from), theta - theta_from: linear in the pose, so the covariance
  // rotates by R(from)^T.
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  R.topLeftCorner<2, 2>() = from.rotation().transpose();
  return R * covariance * R.transpose();
}

}  // namespace parkmap
