// app/studio/frame_scene: a frame's map is drawn into the scene's map layer with each
// vehicle's own size and its label (issue 19: a van's length, class and id).
#include "app/studio/frame_scene.h"

#include <gtest/gtest.h>
#include <vtkPolyData.h>

#include "tests/widgets/gui_test_env.h"

namespace parkmap::studio {
namespace {

TEST(FrameScene, AVanInTheMapIsDrawnWithItsOwnLengthAndLabel) {
  PARKMAP_REQUIRE_DISPLAY();
  auto record = std::make_shared<ScanRecord>();
  record->scan.ranges_m.assign(3, 30.0f);
  record->scan.angle_increment_rad = 0.1;
  record->scan.mark_valid_by_range();  // no returns
  auto map = std::make_shared<VehicleMap>();
  MapVehicle van;
  van.id = 12;
  van.pose = Pose2(20.0, -4.0, 0.0);
  van.length_m = 5.9;
  van.width_m = 2.1;
  van.length_measured = van.width_measured = true;
  van.size_class = SizeClass::kVan;
  map->vehicles = {van};
  auto pipeline = std::make_shared<Frame>();
  pipeline->map = map;
  StudioFrame frame;
  frame.record = record;
  frame.pipeline = pipeline;
  frame.vehicle.length_m = 4.5;  // the model's size: not the one drawn
  frame.vehicle.width_m = 1.8;

  SceneView view;
  FrameScene scene;
  scene.show(view, frame);
  ASSERT_EQ(view.label_count(LayerId::kMap), 1);
  EXPECT_EQ(view.label_text(LayerId::kMap, 0), "12\nvan 5.9 m");
  double b[6];
  view.layer(LayerId::kMap).data()->GetBounds(b);
  EXPECT_NEAR(b[1] - b[0], 5.9, 1e-9);
  EXPECT_NEAR(b[3] - b[2], 2.1, 1e-9);
  EXPECT_NEAR(0.5 * (b[0] + b[1]), 20.0, 1e-9);
  // The map's extent covers the van's box.
  Eigen::Vector2d lo, hi;
  ASSERT_TRUE(scene.extent(lo, hi));
  EXPECT_LE(lo.x(), 20.0 - 2.95 + 1e-9);
  EXPECT_GE(hi.x(), 20.0 + 2.95 - 1e-9);
}

}  // namespace
}  // namespace parkmap::studio
