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
  const std::vector<Eigen::Vector2d> all = submap.points(inserted ? 1 : 0);
  const size_t stride = all.size() / ScanLinkView::kMaxSubmapPoints + 1;
  v->submap_world.reserve(all.size() / stride + 1);
  for (size_t i = 0; i < all.size(); i += stride)
    v->submap_world.push_back(to_world.transform(all[i]));
  return v;
}

}  // namespace parkmap
