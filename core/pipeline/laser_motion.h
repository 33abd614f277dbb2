#pragma once
// Scan matching as the motion of FastSLAM's proposal (slam.motion scan_matching / fused; beyond
// the paper, issue 17). Keeps the laser odometry (core/scanmatch/laser_odometry.h) in its own
// frame, which starts at the world origin, and turns its matches into relative motions with
// covariances for FastSlam::predict_measured / replace_pending_motion. The particles are never
// moved to the laser odometry's pose: only its motion is used, so the vehicles still correct
// them as in the paper. Not thread-safe.
#include <optional>

#include "core/scan/laser_scan.h"
#include "core/scanmatch/laser_odometry.h"
#include "core/scanmatch/velocity_filter.h"
#include "core/slam/motion_estimate.h"
#include "core/slam/slam_options.h"

namespace parkmap {

struct LaserMotionStep {
  ScanMatchResult match;
  double match_ms = 0.0;  // time of the match and the submap insertion
  // The match moved the path (laser only: accepted or degenerate, and within the velocity
  // filter's gate; fused: accepted or degenerate).
  bool used = false;
  // The motion to give FastSLAM. Fused: nullopt when the match was rejected (the caller keeps
  // the odometry). Laser only: always the velocity filter's motion, also when the match was
  // rejected (the last velocity continues); at the first scan no motion.
  std::optional<MotionEstimate> motion;
};

class LaserMotion {
 public:
  LaserMotion(const ScanMatchOptions& scanmatch, const SlamOptions& slam);

  // A wheel-odometry step (previous robot frame) the filter was given since the last match.
  void add_odometry(const Pose2& delta);

  // Laser only: matches `scan` from the velocity filter's prediction (the last pose, moved by
  // the odometry added since if any, then at the filtered velocity for the time since the last
  // scan), and corrects the filter by the match (core/scanmatch/velocity_filter.h). motion is
  // this scan's motion beyond that odometry, for FastSlam::predict_measured, with the filtered
  // velocity's covariance over the scan's time plus scanmatch.motion_sigma_floor_*.
  LaserMotionStep laser_only(const LaserScan& scan);

  // At an update step with odometry: matches from the last matched pose moved by the odometry
  // added since, fuses the two motions by their covariances, and returns the whole motion since
  // the last updated() (what FastSlam::replace_pending_motion takes). Rejected: nullopt, the
  // filter keeps its odometry.
  LaserMotionStep fused(const LaserScan& scan);

  // The filter updated: the motion since then starts again from here.
  void updated();

  const LaserOdometry& odometry() const { return laser_; }
  // The laser odometry's pose after the last match (world frame; fused or laser only).
  const Pose2& pose() const { return pose_; }

 private:
  MotionEstimate odometry_step(const Pose2& delta) const;
  LaserMotionStep match(const LaserScan& scan, const Pose2& guess,
                        const std::function<bool(ScanMatchResult&)>& place = nullptr);

  ScanMatchOptions options_;
  SlamOptions slam_;
  LaserOdometry laser_;
  Pose2 pose_;                     // laser odometry pose after the last match (world frame)
  VelocityFilter filter_;          // laser only: the constant-velocity model of the path
  bool filtering_ = false;         // the filter holds pose_ (no odometry or fused step since)
  double last_t_s_ = 0.0;          // time of the last laser-only scan
  Pose2 last_inserted_;            // laser only: pose of the last scan put into the submap
  MotionEstimate to_match_;        // motion given to the filter since updated(), up to pose_
  MotionEstimate odometry_since_;  // odometry given to the filter since the last match
};

}  // namespace parkmap
