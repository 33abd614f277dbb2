#include "widgets/scene/slam_layers.h"

#include <gtest/gtest.h>
#include <vtkPolyData.h>

#include "widgets/palette.h"

namespace parkmap {
namespace {

MapVehicle vehicle(int id, double x, double length_m, double width_m, SizeClass c) {
  MapVehicle v;
  v.id = id;
  v.pose = Pose2(x, 5.0, 0.0);
  v.length_m = length_m;
  v.width_m = width_m;
  v.size_class = c;
  return v;
}

TEST(SlamLayers, LabelsNameIdClassAndLength) {
  EXPECT_EQ(map_vehicle_label(vehicle(12, 0.0, 5.94, 2.1, SizeClass::kVan)), "12\nvan 5.9 m");
  EXPECT_EQ(map_vehicle_label(vehicle(3, 0.0, 4.46, 1.8, SizeClass::kCar)), "3\ncar 4.5 m");
  EXPECT_EQ(map_vehicle_label(vehicle(7, 0.0, 4.5, 1.8, SizeClass::kUnknown)), "7");
}

// A van is drawn with its own length and width, a double outline and the van colour; its label
// sits at its centre.
TEST(SlamLayers, AVanIsDrawnWithItsOwnSizeAndADoubleOutline) {
  VehicleMap map;
  map.vehicles = {vehicle(12, 10.0, 5.9, 2.1, SizeClass::kVan)};
  PolyBuilder b;
  std::vector<SceneLabel> labels;
  add_map(b, map, 0.0, &labels);
  EXPECT_EQ(b.line_count(), 3);  // outer box, inner box, heading tick
  double bounds[6];
  b.build()->GetBounds(bounds);
  EXPECT_NEAR(bounds[0], 10.0 - 2.95, 1e-9);
  EXPECT_NEAR(bounds[1], 10.0 + 2.95, 1e-9);
  EXPECT_NEAR(bounds[2], 5.0 - 1.05, 1e-9);
  EXPECT_NEAR(bounds[3], 5.0 + 1.05, 1e-9);
  ASSERT_EQ(labels.size(), 1u);
  EXPECT_EQ(labels[0].text, "12\nvan 5.9 m");
  EXPECT_EQ(labels[0].color, palette::map_van());
  EXPECT_NEAR((labels[0].at - Eigen::Vector2d(10.0, 5.0)).norm(), 0.0, 1e-12);
}

TEST(SlamLayers, CarsAndUnknownsHaveOneOutlineInTheMapColour) {
  VehicleMap map;
  map.vehicles = {vehicle(1, 0.0, 4.2, 1.7, SizeClass::kCar),
                  vehicle(2, 8.0, 4.5, 1.8, SizeClass::kUnknown)};
  PolyBuilder b;
  std::vector<SceneLabel> labels;
  add_map(b, map, 0.0, &labels);
  EXPECT_EQ(b.line_count(), 4);  // a box and a tick each
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels[0].color, palette::map_vehicle());
  EXPECT_EQ(labels[1].color, palette::map_vehicle());
  EXPECT_EQ(labels[1].text, "2");
}

TEST(SlamLayers, TheTooltipNamesClassAndSize) {
  MapVehicle v = vehicle(7, 0.0, 5.9, 2.1, SizeClass::kVan);
  v.support = 0.83;
  v.observations = 14;
  EXPECT_EQ(describe_map_vehicle(v).substr(0, 37), "vehicle 7 (van, 5.90 x 2.10 m): suppo");
}

}  // namespace
}  // namespace parkmap
