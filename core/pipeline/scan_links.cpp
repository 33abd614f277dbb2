#include "core/pipeline/scan_links.h"

namespace parkmap {

MotionEstimate match_motion(const ScanMatchResult& match, const Pose2& from,
                            const ScanMatchOptions& options) {
  return {match.motion_from(from), match_motion_covariance(match, from, options)};
}

ScanLinker::ScanLinker(const ScanMatchOptions& options)
    : options_(options), laser_(std::make_shared<LaserOdometry>(options)) {}

std::optional<MotionEstimate> ScanLinker::link(const LaserScan& scan,
                                               const std::optional<Pose2>& odometry,
                                               const Pose2& filter_pose) {
  Pose2 guess;
  if (kept_) {
    const Pose2 motion = odometry && kept_->odometry ? kept_->odometry->between(*odometry)
                                                     : kept_->filter_pose.between(filter_pose);
    guess = kept_->pose * motion;
  }
  auto points = std::make_shared<ScanPoints>(extract_scan_points(scan, options_));
  if (laser_.use_count() > 1) laser_ = std::make_shared<LaserOdometry>(*laser_);
  const ScanMatchResult r = laser_->add_points(*points, guess);
  points->returns.clear();
  points->returns.shrink_to_fit();
  points_ = std::move(points);
  last_match_ = r;
  const ScanMatchStatus s = r.status;
  const bool matched = s == ScanMatchStatus::kAccepted || s == ScanMatchStatus::kDegenerate;
  last_.pose = r.pose;
  last_.odometry = odometry;
  last_.filter_pose = filter_pose;
  // In the submap: matched, the first scan of a submap, or the rejection that restarted it.
  last_.in_submap = matched || s == ScanMatchStatus::kEmptySubmap ||
                    (s == ScanMatchStatus::kLowScore && laser_->consecutive_rejections() == 0);
  // A link only from a step whose scan the submap holds where the graph's pose of it is: the
  // match then measures this scan against that step's (and its predecessors') scans.
  if (!matched || !kept_ || !kept_->in_submap) return std::nullopt;
  return match_motion(r, kept_->pose, options_);
}

void ScanLinker::kept() { kept_ = last_; }

}  // namespace parkmap
