#include "app/studio/gps_overlay.h"

#include "core/mapping/gps_eval.h"

namespace parkmap::studio {

GpsOverlay align_gps(const SharedPath& trajectory, const std::vector<GpsFix>& fixes,
                     const Eigen::Vector2d& antenna_in_robot, double max_gap_s) {
  GpsOverlay out;
  if (fixes.empty() || trajectory.size() < 2) return out;
  Trajectory poses;
  poses.reserve(trajectory.size());
  trajectory.for_each([&](const TimedPose& p) { poses.push_back(p); });
  const std::vector<GpsPair> pairs = match_gps(poses, fixes, max_gap_s, antenna_in_robot);
  if (pairs.size() < 3) return out;
  const GpsErrors e = gps_errors(pairs);
  out.rmse_m = e.rmse_m;
  const Pose2& world_to_gps = e.transform;
  out.fixes_world.reserve(pairs.size());
  for (const GpsPair& p : pairs) out.fixes_world.push_back(world_to_gps.inverse_transform(p.gps));
  return out;
}

}  // namespace parkmap::studio
