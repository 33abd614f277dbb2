// The legend and the scene agree on what applies: a layer that does not apply to the log is not
// listed and not drawn, whatever the user chose; the choice comes back with a log it applies
// to. The default layers leave the stage-1 hypotheses and rejected boxes one click away.
#include "widgets/layer_panel.h"

#include <gtest/gtest.h>

#include <QCheckBox>

#include "tests/widgets/gui_test_env.h"
#include "widgets/scene_view.h"

namespace parkmap {
namespace {

TEST(LayerPanel, DefaultLayersReadAtAGlance) {
  PARKMAP_REQUIRE_DISPLAY();
  SceneView scene;
  LayerPanel panel(&scene);
  for (const auto& info : layer_infos()) {
    const bool on = info.id != LayerId::kRejected && info.id != LayerId::kHypotheses;
    EXPECT_EQ(scene.layer_visible(info.id), on) << info.name;
    EXPECT_EQ(panel.check_box(info.id)->isChecked(), on) << info.name;
  }
  const auto defaults = default_layers();
  EXPECT_EQ(defaults.size(), static_cast<size_t>(kLayerCount - 2));
  // One click away.
  panel.check_box(LayerId::kRejected)->click();
  EXPECT_TRUE(scene.layer_drawn(LayerId::kRejected));
}

TEST(LayerPanel, LayersThatDoNotApplyAreNeitherListedNorDrawn) {
  PARKMAP_REQUIRE_DISPLAY();
  SceneView scene;
  LayerPanel panel(&scene);
  panel.show();
  ASSERT_TRUE(scene.layer_visible(LayerId::kGps));
  scene.set_layer_applicable(LayerId::kGps, false);
  panel.set_applicable(LayerId::kGps, "This log has no GPS fixes.");
  EXPECT_TRUE(scene.layer_visible(LayerId::kGps));  // the user's choice is kept
  EXPECT_FALSE(scene.layer_drawn(LayerId::kGps));
  EXPECT_FALSE(panel.check_box(LayerId::kGps)->isVisible());
  EXPECT_TRUE(panel.check_box(LayerId::kMap)->isVisible());
  // Toggling while it does not apply still records the choice, and draws nothing.
  scene.set_layer_visible(LayerId::kGps, false);
  scene.set_layer_visible(LayerId::kGps, true);
  EXPECT_FALSE(scene.layer_drawn(LayerId::kGps));
  scene.set_layer_applicable(LayerId::kGps, true);
  panel.set_applicable(LayerId::kGps, {});
  EXPECT_TRUE(scene.layer_drawn(LayerId::kGps));
  EXPECT_TRUE(panel.check_box(LayerId::kGps)->isVisible());
  EXPECT_TRUE(panel.check_box(LayerId::kGps)->isChecked());
}

}  // namespace
}  // namespace parkmap
