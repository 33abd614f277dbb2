#include "core/pipeline/laser_motion.h"

#include <chrono>
#include <cmath>

#include "core/pipeline/scan_links.h"
#include "core/slam/motion_model.h"

namespace parkmap {

namespace {

VelocityFilterNoise velocity_noise(const ScanMatchOptions& o) {
  VelocityFilterNoise n;
  n.accel_mps2 = o.velocity_accel_mps2;
  n.yaw_accel_radps2 = o.velocity_yaw_accel_radps2;
  n.gate_chi2 = o.velocity_gate_chi2;
  return n;
}

}  // namespace

LaserMotion::LaserMotion(const ScanMatchOptions& scanmatch, const SlamOptions& slam)
    : options_(scanmatch), slam_(slam), laser_(scanmatch), filter_(velocity_noise(scanmatch)) {}

MotionEstimate LaserMotion::odometry_step(const Pose2& delta) const {
  return {delta, odometry_motion_prior(Pose2(), delta, slam_).cov};
}

void LaserMotion::add_odometry(const Pose2& delta) {
  odometry_since_ = compose_motion(odometry_since_, odometry_step(delta));
  filtering_ = false;
}

LaserMotionStep LaserMotion::match(const LaserScan& scan, const Pose2& guess,
                                   const std::function<bool(ScanMatchResult&)>& place) {
  const auto t0 = std::chrono::steady_clock::now();
  LaserMotionStep step;
  step.match = laser_.add_points(extract_scan_points(scan, options_), guess, place);
  step.match_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return step;
}

LaserMotionStep LaserMotion::laser_only(const LaserScan& scan) {
  const Pose2 after_odometry = pose_ * odometry_since_.delta;
  // After wheel odometry or a fused step (a gap in the odometry, slam.motion auto), the velocity
  // is not known: the filter starts again where the odometry left the path.
  const double dt = filtering_ ? scan.t_s - last_t_s_ : 0.0;
  if (!filtering_) filter_.reset(after_odometry);
  filtering_ = true;
  last_t_s_ = scan.t_s;
  const Pose2 guess = filter_.predict(dt);
  bool used = false;
  LaserMotionStep step = match(scan, guess, [&](ScanMatchResult& r) {
    used = filter_.update(r.pose, match_motion_covariance(r, Pose2(), options_));
    r.pose = filter_.pose();
    // Every scan is matched but, with laser_only_insert_m, only one every so far goes into the
    // submap: its submap_scans then span metres of the drive, not a fraction of a second (at
    // 75 scans/s, 20 scans are 0.7 m).
    const Pose2 moved = last_inserted_.between(r.pose);
    if (std::hypot(moved.x, moved.y) < options_.laser_only_insert_m &&
        std::abs(moved.theta) < options_.laser_only_insert_rad)
      return false;
    last_inserted_ = r.pose;
    return true;
  });
  step.used = used;
  // The first scan of a submap (the first scan, or the rejection that restarted it) went in.
  const ScanMatchStatus s = step.match.status;
  if (s == ScanMatchStatus::kEmptySubmap ||
      (s == ScanMatchStatus::kLowScore && laser_.consecutive_rejections() == 0))
    last_inserted_ = guess;
  to_match_ = compose_motion(to_match_, odometry_since_);
  odometry_since_ = {};
  // A rejected match leaves the prediction: the path goes on at the last velocity. The step's
  // uncertainty is the velocity's over the step (it grows with the time since the last match
  // used), not the pose's: the pose's is an absolute one, summing it per step over the scans
  // between two updates would spread the particles by far more than the path can move.
  const double fm = options_.motion_sigma_floor_m * options_.motion_sigma_floor_m;
  const double fr = options_.motion_sigma_floor_rad * options_.motion_sigma_floor_rad;
  MotionEstimate m{after_odometry.between(filter_.pose()), dt * dt * filter_.velocity_covariance()};
  m.cov += Eigen::Vector3d(fm, fm, fr).asDiagonal();
  to_match_ = compose_motion(to_match_, m);
  pose_ = filter_.pose();
  step.motion = m;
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
    step.used = true;
  }
  pose_ = pose_ * since_match.delta;
  to_match_ = compose_motion(to_match_, since_match);
  odometry_since_ = {};
  filtering_ = false;
  return step;
}

void LaserMotion::updated() { to_match_ = {}; }

}  // namespace parkmap
