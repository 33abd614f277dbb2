#include "app/studio/frame_scene.h"

#include "widgets/palette.h"

namespace parkmap::studio {

namespace {
double z_of(LayerId id) { return layer_info(id).z_m; }
}  // namespace

void FrameScene::show(SceneView& view, const StudioFrame& frame) {
  const LaserScan& scan = frame.record->scan;
  {
    PolyBuilder b;
    add_scan_points(b, scan, frame.sensor_world, {}, z_of(LayerId::kScan));
    view.set_layer_data(LayerId::kScan, b.build());
  }
  history_.add(frame.index, scan_points_world(scan, frame.sensor_world));
  {
    PolyBuilder b;
    history_.build(b, z_of(LayerId::kHistory));
    view.set_layer_data(LayerId::kHistory, b.build());
  }
  {
    PolyBuilder b;
    b.add_arrow(frame.robot_world, 1.5, palette::robot(), z_of(LayerId::kRobot));
    b.add_box(OrientedBox{frame.robot_world, 1.2, 0.8}, palette::robot(), z_of(LayerId::kRobot));
    view.set_layer_data(LayerId::kRobot, b.build());
  }
}

void scan_bounds(const StudioFrame& frame, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
  lo = hi = frame.robot_world.translation();
  for (const auto& p : scan_points_world(frame.record->scan, frame.sensor_world)) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
}

}  // namespace parkmap::studio
