// A map vehicle's size and class from the lengths and widths its views measured.
#include "core/mapping/vehicle_size_estimate.h"

#include <gtest/gtest.h>

#include <cmath>

namespace parkmap {
namespace {

SizeSamples of(std::initializer_list<double> xs) {
  SizeSamples s;
  for (double x : xs) s.add(x);
  return s;
}

TEST(VehicleSizeEstimate, MeasuredSizesAreMeansWithTheirStd) {
  const SizeSamples l = of({4.8, 5.2});
  EXPECT_NEAR(l.mean_m, 5.0, 1e-12);
  EXPECT_NEAR(l.m2, 0.08, 1e-12);
  const VehicleSizeEstimate e =
      estimate_vehicle_size(l, of({1.7, 1.9, 1.8}), VehicleModelOptions{});
  EXPECT_TRUE(e.length_measured);
  EXPECT_NEAR(e.length_m, 5.0, 1e-12);
  // var 0.08 / 1 over n = 2, plus the floor.
  EXPECT_NEAR(e.length_std_m, std::sqrt(0.04 + kLengthFloorStd_m * kLengthFloorStd_m), 1e-12);
  EXPECT_NEAR(e.width_m, 1.8, 1e-12);
  EXPECT_NEAR(e.width_std_m, std::sqrt(0.01 / 3.0 + kWidthFloorStd_m * kWidthFloorStd_m), 1e-12);
  EXPECT_EQ(e.size_class, SizeClass::kCar);
}

TEST(VehicleSizeEstimate, LongVehiclesAreVansAndUnmeasuredOnesUnknown) {
  EXPECT_EQ(estimate_vehicle_size(of({5.6, 5.9}), {}, VehicleModelOptions{}).size_class,
            SizeClass::kVan);
  VehicleModelOptions model;
  model.length_m = 4.7;
  const VehicleSizeEstimate none = estimate_vehicle_size({}, {}, model);
  EXPECT_FALSE(none.length_measured);
  EXPECT_DOUBLE_EQ(none.length_m, 4.7);
  EXPECT_DOUBLE_EQ(none.length_std_m, kUnmeasuredLengthStd_m);
  EXPECT_DOUBLE_EQ(none.width_std_m, kUnmeasuredWidthStd_m);
  EXPECT_EQ(none.size_class, SizeClass::kUnknown);
  // A width alone does not tell a class ...
  EXPECT_EQ(estimate_vehicle_size({}, of({2.2}), model).size_class, SizeClass::kUnknown);
}

TEST(VehicleSizeEstimate, AVanWideVehicleOfUnmeasuredLengthIsAVanOfTheVansLength) {
  // ... unless the van prior says how wide only a van is (gating.van_min_width_m).
  const VanPrior van{2.0, 5.8};
  const VehicleSizeEstimate wide = estimate_vehicle_size({}, of({2.1, 2.05}), {}, van);
  EXPECT_EQ(wide.size_class, SizeClass::kVan);
  EXPECT_DOUBLE_EQ(wide.length_m, 5.8);
  EXPECT_FALSE(wide.length_measured);
  EXPECT_DOUBLE_EQ(wide.length_std_m, kUnmeasuredLengthStd_m);
  EXPECT_NEAR(wide.width_m, 2.075, 1e-12);
  // Narrower than that: still unknown, of the model's length.
  const VehicleSizeEstimate narrow = estimate_vehicle_size({}, of({1.95}), {}, van);
  EXPECT_EQ(narrow.size_class, SizeClass::kUnknown);
  EXPECT_DOUBLE_EQ(narrow.length_m, VehicleModelOptions{}.length_m);
  // A measured length decides over the width: a 4.4 m vehicle 2.1 m wide is a car.
  EXPECT_EQ(estimate_vehicle_size(of({4.4}), of({2.1}), {}, van).size_class, SizeClass::kCar);
}

TEST(VehicleSizeEstimate, TheVanThresholdAllowsForTheMeasuredLengthsBias) {
  // Measured lengths come out about 0.2 m short: a 5.3 m van measures ~5.1 m.
  EXPECT_EQ(
      estimate_vehicle_size(of({kVanMinMeasuredLength_m}), {}, VehicleModelOptions{}).size_class,
      SizeClass::kVan);
  EXPECT_EQ(estimate_vehicle_size(of({kVanMinMeasuredLength_m - 0.01}), {}, VehicleModelOptions{})
                .size_class,
            SizeClass::kCar);
  EXPECT_LT(kVanMinMeasuredLength_m, 5.3);
}

TEST(VehicleSizeEstimate, ClassNamesRoundTrip) {
  for (SizeClass c : {SizeClass::kUnknown, SizeClass::kCar, SizeClass::kVan})
    EXPECT_EQ(parse_size_class(to_string(c)), c);
  EXPECT_FALSE(parse_size_class("truck").has_value());
}

}  // namespace
}  // namespace parkmap
