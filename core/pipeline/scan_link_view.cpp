#include "core/pipeline/scan_link_view.h"

namespace parkmap {

std::shared_ptr<const ScanLinkView> make_scan_link_view(int64_t scan, const ScanMatchResult& match,
                                                        bool linked, const ScanPoints& points,
                                                        const LocalSubmap& submap, bool inserted,
                                                        const Pose2& world_pose) {
  auto v = std::make_shared<ScanLinkView>();
  v->scan = scan;
  v->match = match;
  v->linked = linked;
  v->robot_world = world_pose;
  const PoseFrame robot(world_pose);
  v->scan_world.reserve(points.matched.size());
  for (const Eigen::Vector2d& p : points.matched) v->scan_world.push_back(robot.transform(p));
  // The submap's frame drifts from the world frame (it is the laser odometry's): anchor it at
  // the match, so the matched pose lands on the filter's.
  const PoseFrame to_world(world_pose * match.pose.inverse());
  v->submap_world = submap.points(inserted ? 1 : 0, ScanLinkView::kMaxSubmapPoints);
  for (Eigen::Vector2d& p : v->submap_world) p = to_world.transform(p);
  return v;
}

}  // namespace parkmap
