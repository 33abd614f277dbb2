// The generated parameter panel: every parameter has editors, moving a slider changes the
// value and tells which pipeline effect it has, and presets round-trip through JSON.
#include "widgets/param_panel.h"

#include <gtest/gtest.h>

#include <QCheckBox>
#include <QGroupBox>
#include <QSignalSpy>
#include <QSlider>

#include "core/io/params_json.h"
#include "tests/widgets/gui_test_env.h"

namespace parkmap {
namespace {

TEST(ParamPanel, EveryParameterHasAnEditor) {
  PARKMAP_REQUIRE_DISPLAY();
  ParamPanel panel;
  for (const auto& f : panel.model().fields()) {
    if (f.type == ParamField::Type::kBool) {
      EXPECT_NE(panel.check_box(f.dotted()), nullptr) << f.dotted();
    } else {
      EXPECT_NE(panel.slider(f.dotted()), nullptr) << f.dotted();
    }
  }
}

TEST(ParamPanel, DraggingASliderEmitsTheNewParams) {
  PARKMAP_REQUIRE_DISPLAY();
  ParamPanel panel;
  QSignalSpy spy(&panel, &ParamPanel::params_changed);
  QSlider* s = panel.slider("vehicle.length_m");  // linear over [2, 12]
  ASSERT_NE(s, nullptr);
  s->setValue(300);  // 2 + 0.3 * 10
  ASSERT_EQ(spy.count(), 1);
  EXPECT_NEAR(panel.params().vehicle.length_m, 5.0, 1e-9);
  EXPECT_EQ(spy.at(0).at(1).value<ParamEffect>(), ParamEffect::kRedetect);
  EXPECT_EQ(spy.at(0).at(2).toString(), QString("vehicle.length_m"));
  ASSERT_TRUE(panel.set_value("slam.particles", 250));
  ASSERT_EQ(spy.count(), 2);
  EXPECT_EQ(panel.params().slam.particles, 250);
  EXPECT_EQ(spy.at(1).at(1).value<ParamEffect>(), ParamEffect::kRerunLog);
  // The slider of particles moved with the value.
  EXPECT_EQ(
      panel.slider("slam.particles")->value(),
      slider_from_value(
          panel.model().fields()[static_cast<size_t>(*panel.model().find("slam.particles"))], 250));
}

TEST(ParamPanel, PresetsRoundTripAndResetToDefaults) {
  PARKMAP_REQUIRE_DISPLAY();
  ParamPanel panel;
  panel.set_value("gating.support_threshold", 0.42);
  panel.set_value("histogram.prior_printed_formula", 1.0);
  const QString path = QString::fromStdString(::testing::TempDir()) + "/preset_roundtrip.json";
  QString error;
  ASSERT_TRUE(panel.save_preset(path, &error)) << error.toStdString();
  EXPECT_DOUBLE_EQ(load_params_file(path.toStdString()).gating.support_threshold, 0.42);
  panel.reset_to_defaults();
  EXPECT_DOUBLE_EQ(panel.params().gating.support_threshold, Params{}.gating.support_threshold);
  EXPECT_FALSE(panel.check_box("histogram.prior_printed_formula")->isChecked());
  QSignalSpy spy(&panel, &ParamPanel::params_changed);
  ASSERT_TRUE(panel.load_preset(path, &error)) << error.toStdString();
  EXPECT_EQ(spy.count(), 1);
  EXPECT_DOUBLE_EQ(panel.params().gating.support_threshold, 0.42);
  EXPECT_TRUE(panel.check_box("histogram.prior_printed_formula")->isChecked());
  // A bad preset is refused with the file's name and the problem.
  const QString bad = QString::fromStdString(::testing::TempDir()) + "/preset_bad.json";
  {
    std::FILE* f = std::fopen(bad.toStdString().c_str(), "w");
    std::fputs("{\"gating\": {\"support_threshold\": 7}}", f);
    std::fclose(f);
  }
  EXPECT_FALSE(panel.load_preset(bad, &error));
  EXPECT_TRUE(error.contains("gating.support_threshold")) << error.toStdString();
  EXPECT_DOUBLE_EQ(panel.params().gating.support_threshold, 0.42);
}

TEST(ParamPanel, FieldsWithoutEffectAreDisabledAndSayWhy) {
  PARKMAP_REQUIRE_DISPLAY();
  ParamPanel panel;
  std::map<std::string, QString> off;
  for (const auto& f : panel.model().fields()) {
    if (f.group == "tree") off[f.dotted()] = "trees only";
  }
  off["slam.association_radius_m"] = "replaced";
  panel.set_inapplicable(off);
  EXPECT_FALSE(panel.field_enabled("tree.max_range_m"));
  EXPECT_FALSE(panel.field_enabled("slam.association_radius_m"));
  EXPECT_TRUE(panel.field_enabled("slam.particles"));
  EXPECT_TRUE(panel.field_enabled("histogram.peak_threshold"));
  EXPECT_FALSE(panel.field_enabled("no.such_field"));
  QSlider* radius = panel.slider("slam.association_radius_m");
  ASSERT_NE(radius, nullptr);
  EXPECT_TRUE(radius->toolTip().startsWith("replaced")) << radius->toolTip().toStdString();
  EXPECT_TRUE(radius->toolTip().contains("slam.association_radius_m"));  // its own tip follows
  // A group with no field in effect says so in its title; a partly affected one does not.
  QGroupBox* tree = nullptr;
  QGroupBox* slam = nullptr;
  for (QGroupBox* g : panel.findChildren<QGroupBox*>()) {
    if (g->title().startsWith("tree")) tree = g;
    if (g->title().startsWith("slam")) slam = g;
  }
  ASSERT_TRUE(tree && slam);
  EXPECT_FALSE(tree->isEnabled());
  EXPECT_TRUE(tree->title().contains("no effect")) << tree->title().toStdString();
  EXPECT_TRUE(slam->isEnabled());
  EXPECT_EQ(slam->title(), QString("slam"));
  // Applicable again: everything back, values untouched.
  const double radius_value = panel.params().slam.association_radius_m;
  panel.set_inapplicable({});
  EXPECT_TRUE(panel.field_enabled("tree.max_range_m"));
  EXPECT_TRUE(tree->isEnabled());
  EXPECT_EQ(tree->title(), QString("tree"));
  EXPECT_FALSE(radius->toolTip().startsWith("replaced"));
  EXPECT_DOUBLE_EQ(panel.params().slam.association_radius_m, radius_value);
}

}  // namespace
}  // namespace parkmap
