#pragma once
// Scan-matching links between the refinement's steps (mapping.refine_scan_links; beyond the
// paper, issue 18). Each update step's scan is matched against a submap of the previous steps'
// scans from a guess (the odometry's motion since the last step, or the filter's without
// odometry); the motion found from the last step to this one, with its covariance, becomes a
// factor of the pose graph (core/graph/pose_graph.h). Independent of the filter's own scan
// matching (slam.motion): it runs whatever drives the particles. Not thread-safe; copies share
// their submap until they next link (a copy must not link while another one does).
#include <memory>
#include <optional>

#include "core/geometry/pose2.h"
#include "core/scan/laser_scan.h"
#include "core/scanmatch/laser_odometry.h"
#include "core/slam/motion_estimate.h"

namespace parkmap {

// A match turned into a motion from `from` (robot pose, the submap's frame) for a filter or a
// graph, with match_motion_covariance (scan_matcher.h).
MotionEstimate match_motion(const ScanMatchResult& match, const Pose2& from,
                            const ScanMatchOptions& options);

class ScanLinker {
 public:
  explicit ScanLinker(const ScanMatchOptions& options);

  // A new step's scan. `odometry`: the step's odometry pose (any fixed frame) when the odometry
  // links it to the previous step, else nullopt; `filter_pose`: the filter's pose estimate now
  // (world frame), the guess's motion without odometry. Returns the link from the last kept
  // step (previous step's robot frame), or nullopt.
  std::optional<MotionEstimate> link(const LaserScan& scan, const std::optional<Pose2>& odometry,
                                     const Pose2& filter_pose);
  // The step last linked became a step of its own (it was not folded into the previous one:
  // mapping.refine_keyframe_m). The next link starts from it.
  void kept();

  // The scan points of the step last linked (robot frame; its returns dropped: only what a
  // submap and a match need), for loop closure.
  const std::shared_ptr<const ScanPoints>& last_points() const { return points_; }
  // The match of the step last linked (poses in the submap's frame), whether that step's scan
  // went into the submap, and the submap as it is now, for drawing.
  const ScanMatchResult& last_match() const { return last_match_; }
  bool last_in_submap() const { return last_.in_submap; }
  const LocalSubmap& submap() const { return laser_->submap(); }

 private:
  struct Anchor {
    Pose2 pose;                     // matched (or guessed) pose, submap frame
    bool in_submap = false;         // its scan is in the submap at that pose
    std::optional<Pose2> odometry;  // its odometry pose
    Pose2 filter_pose;
  };
  ScanMatchOptions options_;
  // Shared between copies until one of them matches (copy on write): the studio keeps a copy of
  // the pipeline every 200 scans, and the submap's distance grids are most of its size.
  std::shared_ptr<LaserOdometry> laser_;
  std::optional<Anchor> kept_;  // the last kept step
  Anchor last_;                 // the step last linked
  std::shared_ptr<const ScanPoints> points_;
  ScanMatchResult last_match_;
};

}  // namespace parkmap
