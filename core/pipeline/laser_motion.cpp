#include "core/pipeline/laser_motion.h"

#include <chrono>

#include "core/pipeline/scan_links.h"
#include "core/slam/motion_model.h"

namespace parkmap {

LaserMotion::LaserMotion(const ScanMatchOptions& scanmatch, const SlamOptions& slam)
    : options_(scanmatch), slam_(slam), laser_(scanmatch) {}

MotionEstimate LaserMotion::odometry_step(const Pose2& delta) const {
  return {delta, odometry_motion_prior(Pose2(), delta, slam_).cov};
}

void LaserMotion::add_odometry(const Pose2& delta) {
  odometry_since_ = compose_motion(odometry_since_, odometry_step(delta));
}

LaserMotionStep LaserMotion::match(const LaserScan& scan, const Pose2& guess) {
  const auto t0 = std::chrono::steady_clock::now();
  LaserMotionStep step;
  step.match = laser_.add_scan(scan, guess);
  step.match_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return step;
}

LaserMotionStep LaserMotion::laser_only(const LaserScan& scan) {
  const Pose2 after_odometry = pose_ * odometry_since_.delta;
  LaserMotionStep step = match(scan, after_odometry * velocity_);
  to_match_ = compose_motion(to_match_, odometry_since_);
  odometry_since_ = {};
  const ScanMatchStatus s = step.match.status;
  if (s == ScanMatchStatus::kAccepted || s == ScanMatchStatus::kDegenerate) {
    const MotionEstimate m = match_motion(step.match, after_odometry, options_);
    to_match_ = compose_motion(to_match_, m);
    pose_ = step.match.pose;
    velocity_ = m.delta;
    step.motion = m;
  } else {
    // Held still (the first scan, or nothing usable): no velocity to assume any more.
    pose_ = after_odometry;
    velocity_ = Pose2();
  }
  return step;
}

LaserMotionStep LaserMotion::fused(const LaserScan& scan) {
  const Pose2 guess = pose_ * odometry_since_.delta;
  LaserMotionStep step = match(scan, guess);
  const ScanMatchStatus s = step.match.status;
  MotionEstimate since_match = odometry_since_;
  if (s == ScanMatchStatus::kAccepted || s == ScanMatchStatus::kDegenerate) {
    since_match = fuse_motions(odometry_since_, match_motion(step.match, pose_, options_));
    step.motion = compose_motion(to_match_, since_match);
  }
  pose_ = pose_ * since_match.delta;
  to_match_ = compose_motion(to_match_, since_match);
  odometry_since_ = {};
  velocity_ = Pose2();
  return step;
}

void LaserMotion::updated() { to_match_ = {}; }

}  // namespace parkmap
