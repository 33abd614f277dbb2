#include "core/pipeline/structure_context.h"

#include <cmath>

#include "core/detection/context_length.h"
#include "core/detection/inside_seen.h"
#include "core/geometry/angle.h"

namespace parkmap {

StructureContext::StructureContext(const StructureOptions& options,
                                   const ScanMatchOptions& scanmatch)
    : options_(options), sizes_(options) {
  if (options.context_scan_match != 0) laser_.emplace(scanmatch);
}

Pose2 StructureContext::placed(const Pose2& motion_pose) const {
  if (!laser_ || scans_.empty()) return motion_pose;
  return last_kept_ * last_motion_.between(motion_pose);
}

void StructureContext::clear() {
  scans_.clear();
  sizes_.clear();
  if (laser_) laser_->reset();
}

void StructureContext::add(const LaserScan& scan, const Pose2& motion_pose, bool motion_matched) {
  if (options_.context_scans <= 0) return;
  if (!scans_.empty()) {
    const Pose2 moved = last_motion_.between(motion_pose);  // = last_kept_.between(placed(...))
    constexpr double kTurn_rad = 0.1745;  // 10 degrees: a turn shows new faces too
    if (moved.translation().norm() < options_.context_spacing_m &&
        std::abs(moved.theta) < kTurn_rad)
      return;
  }
  // The match corrects the motion since the last kept scan (the predicted pose when it finds
  // nothing: a rejected match, too few points).
  Pose2 robot = placed(motion_pose);
  if (laser_ && !motion_matched) robot = laser_->add_scan(scan, robot).pose;
  std::vector<Eigen::Vector2d> points;
  points.reserve(static_cast<size_t>(scan.size()));
  const double r2 = options_.context_radius_m * options_.context_radius_m;
  const PoseFrame frame(robot * scan.sensor_in_robot);
  for (int i = 0; i < scan.size(); ++i) {
    if (!scan.is_valid(i)) continue;
    const Eigen::Vector2d p = scan.point(i);
    if (p.squaredNorm() <= r2) points.push_back(frame.transform(p));
  }
  scans_.push_back(std::move(points));
  while (static_cast<int>(scans_.size()) > options_.context_scans) scans_.pop_front();
  last_kept_ = robot;
  last_motion_ = motion_pose;
}

std::vector<Eigen::Vector2d> StructureContext::points_around(const Pose2& sensor_pose) const {
  std::vector<Eigen::Vector2d> out;
  const double r2 = options_.context_radius_m * options_.context_radius_m;
  const PoseFrame frame(sensor_pose);
  for (const auto& s : scans_) {
    for (const auto& p : s) {
      if ((p - sensor_pose.translation()).squaredNorm() <= r2)
        out.push_back(frame.inverse_transform(p));
    }
  }
  return out;
}

bool StructureContext::applies_to(const Detection& d) const {
  const bool checks = options_.max_points_inside >= 0 || options_.side_continuation_m > 0.0 ||
                      options_.attach_min_length_m > 0.0 || options_.context_length_gap_m > 0.0 ||
                      options_.recent_size_end_m > 0.0;
  return checks && !scans_.empty() && d.accepted_count() > 0;
}

void StructureContext::check(Detection& d, const Pose2& sensor_pose,
                             const GatingOptions& gating) const {
  const ContextPoints indexed(points_around(sensor_pose));
  reject_by_context(d, indexed, gating.outer_ratio, options_);
  for (auto& h : d.hypotheses) {
    if (!h.accepted || h.length_to_end) continue;
    const RecentSizes::Sizes recent = sizes_.sizes_of(h.box, sensor_pose);
    if (recent.length_m) {
      h.box = with_length_from_seen_end(h.box, *recent.length_m);
      h.recent_length = true;
      continue;
    }
    // A van's width measured a moment ago makes it a van here too (pose_refinement.h).
    if (recent.width_m && gating.van_width(*recent.width_m) &&
        h.box.length_m < gating.van_length_m) {
      h.box = with_length_from_seen_end(h.box, gating.van_length_m);
      h.recent_length = true;
    }
    lengthen_from_context(h, indexed, gating, options_);
  }
}

}  // namespace parkmap
