#pragma once
// Test helpers for the closure searches (loop_closure_test, long_links_test): a drive along a
// polyline, its exact scans of a ray-cast world, and a dead reckoning of it that drifts.
#include <cmath>
#include <memory>
#include <vector>

#include "core/geometry/angle.h"
#include "core/mapping/refinement_step.h"
#include "core/scanmatch/scan_points.h"
#include "tests/core/scanmatch/scan_world_helpers.h"

namespace parkmap::test {

// Poses every `step_m` along a polyline of corners, heading along each leg.
inline std::vector<Pose2> drive(const std::vector<Eigen::Vector2d>& corners, double step_m) {
  std::vector<Pose2> out;
  for (size_t k = 0; k + 1 < corners.size(); ++k) {
    const Eigen::Vector2d d = corners[k + 1] - corners[k];
    const double heading = std::atan2(d.y(), d.x());
    const int n = static_cast<int>(std::round(d.norm() / step_m));
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d p = corners[k] + d * (static_cast<double>(i) / n);
      out.emplace_back(p.x(), p.y(), heading);
    }
  }
  return out;
}

inline std::vector<std::shared_ptr<const ScanPoints>> scans(const World& world,
                                                            const std::vector<Pose2>& truth,
                                                            const ScanMatchOptions& o,
                                                            double fov_rad = kPi) {
  std::vector<std::shared_ptr<const ScanPoints>> out;
  for (const Pose2& p : truth)
    out.push_back(
        std::make_shared<const ScanPoints>(extract_scan_points(cast(world, p, 361, fov_rad), o)));
  return out;
}

// Dead reckoning of the true motion with a heading error of `drift_rad` per step.
inline std::vector<Pose2> drifted(const std::vector<Pose2>& truth, double drift_rad) {
  std::vector<Pose2> out{truth.front()};
  for (size_t i = 1; i < truth.size(); ++i)
    out.push_back(out.back() * truth[i - 1].between(truth[i]) * Pose2(0.0, 0.0, drift_rad));
  return out;
}

// One step per pose with `odometry` as its dead reckoning, each linked to the one before.
inline RefinementSteps odometry_steps(const std::vector<Pose2>& odometry) {
  RefinementSteps steps;
  for (size_t i = 0; i < odometry.size(); ++i) {
    RefinementStep s;
    s.scan = static_cast<int64_t>(i);
    s.odometry = odometry[i];
    s.linked = i > 0;
    steps.push_back(std::make_shared<const RefinementStep>(std::move(s)));
  }
  return steps;
}

}  // namespace parkmap::test
