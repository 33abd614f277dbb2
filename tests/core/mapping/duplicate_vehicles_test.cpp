// Duplicates after the refinement (core/mapping/duplicate_vehicles.h): two vehicles on one place
// become the better observed one; neighbours in a row 2.5 m apart stay two.
#include "core/mapping/duplicate_vehicles.h"

#include <gtest/gtest.h>

namespace parkmap {
namespace {

MapVehicle vehicle(int id, double x, double y, double theta, int observations, double first_s,
                   double last_s) {
  MapVehicle v;
  v.id = id;
  v.pose = Pose2(x, y, theta);
  v.observations = observations;
  v.first_seen_s = first_s;
  v.last_seen_s = last_s;
  v.support = 0.1 * id;
  return v;
}

TEST(DuplicateVehicles, TwoOnOnePlaceBecomeTheBetterObservedOne) {
  // A row of perpendicular bays 2.5 m apart (axes across the row), and a second landmark of the
  // middle car from a later pass, 0.1 m and 0.02 rad off it.
  std::vector<MapVehicle> v{
      vehicle(1, 0.0, 0.0, 1.57, 12, 10.0, 20.0), vehicle(2, 2.5, 0.0, 1.57, 9, 11.0, 21.0),
      vehicle(3, 5.0, 0.0, 1.57, 8, 12.0, 22.0), vehicle(4, 2.6, 0.05, 1.59, 15, 300.0, 310.0)};
  const std::vector<int> into = merge_duplicate_vehicles(v, 0.3);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0].id, 1);
  EXPECT_EQ(v[1].id, 3);
  EXPECT_EQ(v[2].id, 4);  // the better observed of the two stays, with both's sightings
  EXPECT_EQ(v[2].observations, 24);
  EXPECT_DOUBLE_EQ(v[2].first_seen_s, 11.0);
  EXPECT_DOUBLE_EQ(v[2].last_seen_s, 310.0);
  EXPECT_DOUBLE_EQ(v[2].support, 0.4);
  EXPECT_DOUBLE_EQ(v[2].pose.x, 2.6);
  EXPECT_EQ(into, (std::vector<int>{0, 2, 1, 2}));
}

TEST(DuplicateVehicles, OffMergesNothing) {
  std::vector<MapVehicle> v{vehicle(1, 0.0, 0.0, 0.0, 5, 0.0, 1.0),
                            vehicle(2, 0.0, 0.0, 0.0, 5, 0.0, 1.0)};
  EXPECT_EQ(merge_duplicate_vehicles(v, -1.0), (std::vector<int>{0, 1}));
  EXPECT_EQ(v.size(), 2u);
  // On: identical boxes are one; the earlier stays on a tie.
  EXPECT_EQ(merge_duplicate_vehicles(v, 0.3), (std::vector<int>{0, 0}));
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].id, 1);
}

}  // namespace
}  // namespace parkmap
