#include "widgets/param_model.h"

#include <gtest/gtest.h>

#include "core/io/params_json.h"

namespace parkmap {
namespace {

TEST(ParamModel, ListsEveryParameterOfParamsInOrder) {
  const ParamModel m;
  const auto rows = describe_params();  // core's own walk of the same visit()
  ASSERT_EQ(m.fields().size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(m.fields()[i].dotted(), rows[i].name);
    EXPECT_EQ(m.fields()[i].spec.min, rows[i].min);
    EXPECT_EQ(m.fields()[i].spec.max, rows[i].max);
  }
  ASSERT_TRUE(m.find("vehicle.length_m").has_value());
  EXPECT_DOUBLE_EQ(m.value(*m.find("vehicle.length_m")), 4.5);
  EXPECT_FALSE(m.find("vehicle.nope").has_value());
}

TEST(ParamModel, SetValueClampsRoundsAndReportsChange) {
  ParamModel m;
  const int len = *m.find("vehicle.length_m");
  EXPECT_TRUE(m.set_value(len, 5.0));
  EXPECT_DOUBLE_EQ(m.params().vehicle.length_m, 5.0);
  EXPECT_FALSE(m.set_value(len, 5.0));
  m.set_value(len, 1000.0);
  EXPECT_DOUBLE_EQ(m.params().vehicle.length_m, m.fields()[static_cast<size_t>(len)].spec.max);
  const int particles = *m.find("slam.particles");
  m.set_value(particles, 41.6);
  EXPECT_EQ(m.params().slam.particles, 42);
  EXPECT_DOUBLE_EQ(m.default_value(len), 4.5);
}

TEST(ParamModel, GroupsMapToTheirEffect) {
  EXPECT_EQ(effect_of_group("histogram"), ParamEffect::kRedetect);
  EXPECT_EQ(effect_of_group("gating"), ParamEffect::kRedetect);
  EXPECT_EQ(effect_of_group("slam"), ParamEffect::kRerunLog);
  EXPECT_EQ(effect_of_group("mapping"), ParamEffect::kRerunLog);
  // The landmark kind and the tree extractor change what SLAM maps.
  EXPECT_EQ(effect_of_group("pipeline"), ParamEffect::kRerunLog);
  EXPECT_EQ(effect_of_group("tree"), ParamEffect::kRerunLog);
}

TEST(ParamSlider, LinearAndLogarithmicScalesRoundTrip) {
  ParamField lin{"g", "f", ParamField::Type::kDouble, FieldSpec{0.0, 10.0, "m", ""}};
  EXPECT_EQ(slider_from_value(lin, 2.5), 250);
  EXPECT_DOUBLE_EQ(value_from_slider(lin, 250), 2.5);
  ParamField lg{"g", "f", ParamField::Type::kDouble, FieldSpec{0.01, 10.0, "m", ""}};
  EXPECT_EQ(slider_from_value(lg, 0.01), 0);
  EXPECT_EQ(slider_from_value(lg, 10.0), 1000);
  EXPECT_EQ(slider_from_value(lg, std::sqrt(0.1)), 500);  // geometric middle of 0.01..10
  EXPECT_NEAR(value_from_slider(lg, 500), std::sqrt(0.1), 1e-12);
  ParamField small_int{"g", "n", ParamField::Type::kInt, FieldSpec{2, 100, "", ""}};
  EXPECT_EQ(slider_steps(small_int), 98);
  EXPECT_EQ(slider_from_value(small_int, 7), 5);
  EXPECT_DOUBLE_EQ(value_from_slider(small_int, 5), 7.0);
}

}  // namespace
}  // namespace parkmap
