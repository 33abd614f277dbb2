#include "widgets/scene/match_layers.h"

#include "widgets/palette.h"

namespace parkmap {

void add_scan_link(PolyBuilder& out, const ScanLinkView& link, double z, double ring_m) {
  for (const Eigen::Vector2d& p : link.submap_world) out.add_point(p, palette::submap_points(), z);
  const bool rejected = link.rejected();
  const QColor scan = rejected ? palette::rejected_match() : palette::matched_scan();
  // Slightly above the submap, so the scan wins where they coincide (a good match).
  for (const Eigen::Vector2d& p : link.scan_world) out.add_point(p, scan, z + 0.001);
  if (rejected) {
    // A scan without returns has nothing to draw in red: the ring says "rejected" anyway.
    out.add_ellipse(link.robot_world.translation(), Eigen::Matrix2d::Identity() * ring_m * ring_m,
                    1.0, scan, z + 0.001);
  }
}

void add_loop_closures(PolyBuilder& out, const LoopClosureView& loops, double z, double origin_m) {
  for (const bool accepted : {false, true}) {
    const QColor c = accepted ? palette::loop_accepted() : palette::loop_refused();
    for (const LoopClosureView::Link& l : loops.links) {
      if (l.accepted == accepted)
        out.add_line(l.from.translation(), l.to.translation(), c, z + (accepted ? 0.001 : 0.0));
    }
  }
  for (const Pose2& o : loops.submap_origins)
    out.add_box(OrientedBox{o, origin_m, origin_m}, palette::submap_origin(), z + 0.002);
}

}  // namespace parkmap
