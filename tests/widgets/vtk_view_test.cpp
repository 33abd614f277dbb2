// VtkView renders real pixels under Xvfb (PLATFORM.md recipe), and its projection helpers agree
// with where VTK actually draws.
#include "widgets/vtk_view.h"

#include <gtest/gtest.h>

#include <vtkRenderer.h>
#include <QCoreApplication>
#include <QImage>

#include "tests/widgets/gui_test_env.h"
#include "widgets/palette.h"
#include "widgets/scene/poly_builder.h"
#include "widgets/scene/scene_layer.h"

namespace parkmap {
namespace {

QImage render(VtkView& view) {
  view.show();
  for (int i = 0; i < 5; ++i) QCoreApplication::processEvents();
  return view.grabFramebuffer();
}

TEST(VtkView, DrawsPointsWhereWidgetPosOfProjectsThem) {
  PARKMAP_REQUIRE_DISPLAY();
  VtkView view;
  view.resize(400, 300);
  SceneLayer layer(LayerId::kScan);
  layer.set_point_size(8.0);
  PolyBuilder b;
  const QColor red(230, 20, 20), blue(20, 20, 230);
  b.add_point({5.0, 0.0}, red);
  b.add_point({-6.0, 4.0}, blue);
  layer.set_data(b.build());
  view.renderer()->AddActor(layer.actor());
  view.fit_world_rect({-10.0, -10.0}, {10.0, 10.0}, 0.0);

  const QImage img = render(view);
  ASSERT_EQ(img.width(), 400);
  ASSERT_EQ(img.height(), 300);
  // 20 m of height over 300 px; x spans more than 20 m at this aspect.
  EXPECT_NEAR(view.metres_per_pixel(), 20.0 / 300.0, 1e-9);
  const QPointF pr = view.widget_pos_of({5.0, 0.0});
  const QPointF pb = view.widget_pos_of({-6.0, 4.0});
  EXPECT_NEAR(pr.x(), 200.0 + 5.0 / (20.0 / 300.0), 1.0);
  EXPECT_NEAR(pr.y(), 150.0, 1.0);
  EXPECT_NEAR(pb.y(), 150.0 - 4.0 / (20.0 / 300.0), 1.0);  // world +y is up on screen
  EXPECT_GT(test::count_color_near(img, pr, 3, red), 10);
  EXPECT_GT(test::count_color_near(img, pb, 3, blue), 10);
  EXPECT_EQ(test::count_color_near(img, pr, 3, blue), 0);
  // Elsewhere the background colour.
  EXPECT_LT(test::color_distance(img.pixelColor(20, 20), palette::background()), 3.0);
  EXPECT_EQ(img.pixelColor(20, 20).alpha(), 255);
}

// The widget paints the last render and renders again only when told the scene changed (issue 8:
// a raster widget painting a read-back image): a grab of the widget shows the new data after
// request_render, and a paint without a change repeats the same pixels.
TEST(VtkView, PaintsTheNewSceneAfterRequestRender) {
  PARKMAP_REQUIRE_DISPLAY();
  VtkView view;
  view.resize(200, 160);
  SceneLayer layer(LayerId::kScan);
  layer.set_point_size(10.0);
  const QColor red(230, 20, 20), blue(20, 20, 230);
  PolyBuilder b;
  b.add_point({2.0, 1.0}, red);
  layer.set_data(b.build());
  view.renderer()->AddActor(layer.actor());
  view.fit_world_rect({-10.0, -10.0}, {10.0, 10.0}, 0.0);
  view.show();
  for (int i = 0; i < 5; ++i) QCoreApplication::processEvents();
  const QPointF at = view.widget_pos_of({2.0, 1.0});
  const QImage first = view.grab().toImage();
  EXPECT_GT(test::count_color_near(first, at, 3, red), 10);
  EXPECT_EQ(view.grab().toImage(), first);
  b.clear();
  b.add_point({2.0, 1.0}, blue);
  layer.set_data(b.build());
  view.request_render();
  const QImage second = view.grab().toImage();
  EXPECT_GT(test::count_color_near(second, at, 3, blue), 10);
  EXPECT_EQ(test::count_color_near(second, at, 3, red), 0);
}

TEST(VtkView, WorldAtInvertsWidgetPosOf) {
  PARKMAP_REQUIRE_DISPLAY();
  VtkView view;
  view.resize(320, 240);
  view.fit_world_rect({0.0, 0.0}, {40.0, 30.0}, 0.0);
  view.rotate_view_deg(30.0);
  for (const Eigen::Vector2d& w : {Eigen::Vector2d(3.0, 4.0), Eigen::Vector2d(31.0, 22.5)}) {
    const auto back = view.world_at(view.widget_pos_of(w));
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR(back->x(), w.x(), 1e-6);
    EXPECT_NEAR(back->y(), w.y(), 1e-6);
  }
}

TEST(VtkView, ZoomKeepsTheAnchorFixedAndPanMovesTheView) {
  PARKMAP_REQUIRE_DISPLAY();
  VtkView view;
  view.resize(300, 300);
  view.fit_world_rect({-10.0, -10.0}, {10.0, 10.0}, 0.0);
  const QPointF anchor(250.0, 80.0);
  const Eigen::Vector2d before = *view.world_at(anchor);
  view.zoom_at(anchor, 2.0);
  const Eigen::Vector2d after = *view.world_at(anchor);
  EXPECT_NEAR((after - before).norm(), 0.0, 1e-6);
  EXPECT_NEAR(view.metres_per_pixel(), 20.0 / 300.0 / 2.0, 1e-9);
  // Dragging the content 30 px to the right shows what was 30 px to the left at the centre.
  const Eigen::Vector2d left_of_centre = *view.world_at({120.0, 150.0});
  view.pan_pixels({30.0, 0.0});
  EXPECT_NEAR((*view.world_at({150.0, 150.0}) - left_of_centre).norm(), 0.0, 1e-6);
}

TEST(VtkView, OrbitModeStillProjectsTheGround) {
  PARKMAP_REQUIRE_DISPLAY();
  VtkView view;
  view.resize(300, 300);
  view.fit_world_rect({-10.0, -10.0}, {10.0, 10.0}, 0.0);
  view.set_camera_mode(VtkView::CameraMode::kOrbit3D);
  EXPECT_EQ(view.camera_mode(), VtkView::CameraMode::kOrbit3D);
  const auto centre = view.world_at({150.0, 150.0});
  ASSERT_TRUE(centre.has_value());
  EXPECT_NEAR(centre->norm(), 0.0, 1e-6);
  // Tilted: a point north of the centre appears higher on screen, less than in top-down.
  const QPointF north = view.widget_pos_of({0.0, 5.0});
  EXPECT_LT(north.y(), 150.0);
  EXPECT_GT(north.y(), 150.0 - 5.0 / (20.0 / 300.0) + 1.0);
}

}  // namespace
}  // namespace parkmap
