#include "widgets/measure_tool.h"

#include <gtest/gtest.h>

namespace parkmap {
namespace {

TEST(MeasureTool, DistanceAndBearingOfTwoClicks) {
  MeasureTool m;
  EXPECT_FALSE(m.click({1.0, 1.0}));
  EXPECT_FALSE(m.complete());
  EXPECT_TRUE(m.click({4.0, 5.0}));
  EXPECT_DOUBLE_EQ(m.distance_m(), 5.0);
  EXPECT_NEAR(m.bearing_deg(), 53.130102354, 1e-6);
  EXPECT_EQ(m.describe(), QString("5.00 m, bearing 53.1 deg"));
  // A third click starts a new measurement.
  EXPECT_FALSE(m.click({0.0, 0.0}));
  EXPECT_FALSE(m.complete());
  EXPECT_TRUE(m.click({-2.0, 0.0}));
  EXPECT_DOUBLE_EQ(m.bearing_deg(), 180.0);
  m.click({0.0, 0.0});
  m.click({0.0, -3.0});
  EXPECT_DOUBLE_EQ(m.bearing_deg(), -90.0);
}

TEST(MeasureTool, OverlayHasTwoCrossesAndTheLine) {
  MeasureTool m;
  m.click({0.0, 0.0});
  m.click({3.0, 0.0});
  PolyBuilder b;
  m.build(b, 0.1);
  EXPECT_EQ(b.line_count(), 5);
}

}  // namespace
}  // namespace parkmap
