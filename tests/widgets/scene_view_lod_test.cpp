// The scene view's level of detail (issue 8): renders within the settle time of a camera change
// draw large point layers from their decimated copy, and the view renders once more at full
// detail by itself when the camera stops.
#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QImage>
#include <random>

#include "tests/widgets/gui_test_env.h"
#include "widgets/scene/poly_builder.h"
#include "widgets/scene_view.h"

namespace parkmap {
namespace {

void process_events_for(int ms) {
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < ms) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
}

TEST(SceneViewLod, CameraChangesDrawTheCopyUntilTheCameraStops) {
  PARKMAP_REQUIRE_DISPLAY();
  SceneView view;
  view.resize(400, 300);
  view.show();
  process_events_for(50);
  view.set_interaction_settle_ms(100);
  SceneLayer& history = view.layer(LayerId::kHistory);
  history.set_lod_options({2000});
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  PolyBuilder b;
  for (int i = 0; i < 20000; ++i) b.add_point({u(rng), u(rng)}, QColor(90, 90, 90));
  view.set_layer_data(LayerId::kHistory, b.build());
  ASSERT_NE(history.lod().poly, nullptr);
  EXPECT_LE(history.lod().poly->GetNumberOfPoints(), 2000);
  vtkMapper* full = history.actor()->GetMapper();

  EXPECT_FALSE(view.interacting());
  (void)view.grabFramebuffer();
  EXPECT_EQ(history.actor()->GetMapper(), full);  // a still camera: full detail

  view.pan_pixels({10.0, 0.0});
  EXPECT_TRUE(view.interacting());
  (void)view.grabFramebuffer();
  EXPECT_TRUE(history.coarse());
  EXPECT_EQ(history.actor()->GetMapper()->GetInput(), history.lod().poly.Get());

  // The settle timer ends the interaction and repaints: the layer is back at full detail
  // without another camera change or an explicit render.
  process_events_for(400);
  EXPECT_FALSE(view.interacting());
  EXPECT_FALSE(history.coarse());
  EXPECT_EQ(history.actor()->GetMapper(), full);

  // Settle time 0: no interactive renders at all (the behaviour before the level of detail).
  view.set_interaction_settle_ms(0);
  view.zoom_at({200.0, 150.0}, 1.25);
  EXPECT_FALSE(view.interacting());
  (void)view.grabFramebuffer();
  EXPECT_EQ(history.actor()->GetMapper(), full);
}

}  // namespace
}  // namespace parkmap
