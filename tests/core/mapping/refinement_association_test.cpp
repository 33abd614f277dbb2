#include "core/mapping/refinement_association.h"

#include <gtest/gtest.h>

namespace parkmap {
namespace {

// An observation of a vehicle 5 m ahead of the sensor, its axis across the view.
RefinementObservation ahead(double x_m) {
  RefinementObservation ob;
  ob.z = Eigen::Vector3d(x_m, 0.0, 0.0);
  ob.noise = Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal();
  return ob;
}

TEST(NearestVehicle, TheNearestWithinTheGateIsChosenAndNoneBeyondIt) {
  const Pose2 sensor(10.0, 0.0, 0.0);
  const std::vector<Pose2> vehicles = {Pose2(17.5, 0.0, 0.0), Pose2(15.1, 0.0, 0.0),
                                       Pose2(14.6, 0.0, 0.0)};
  EXPECT_EQ(nearest_vehicle(sensor, ahead(5.0), vehicles, {}, 16.0), 1);   // 0.1 m beats 0.4 m
  EXPECT_EQ(nearest_vehicle(sensor, ahead(6.5), vehicles, {}, 16.0), -1);  // 1 m: d2 = 25
  // The axis is compared modulo pi: a vehicle heading the other way is the same place.
  EXPECT_EQ(nearest_vehicle(sensor, ahead(7.5), {Pose2(17.5, 0.0, 3.14159265)}, {}, 16.0), 0);
}

TEST(NearestVehicle, AModelLengthViewIsRecentredWithTheVehiclesLength) {
  // Seen from its near end with the model's 4.5 m: the centre 2.25 m behind the end. A 6.1 m
  // van's centre is 0.8 m farther, out of a tight gate unless the view is re-centred.
  RefinementObservation ob = ahead(5.0);
  ob.anchor_x = -1;  // the centre lies beyond the seen end (recentred(), refinement_step.h)
  ob.length_m = 4.5;
  const std::vector<Pose2> van = {Pose2(15.8, 0.0, 0.0)};
  EXPECT_EQ(nearest_vehicle(Pose2(10.0, 0.0, 0.0), ob, van, {}, 4.0), -1);
  EXPECT_EQ(nearest_vehicle(Pose2(10.0, 0.0, 0.0), ob, van, {6.1}, 4.0), 0);
  // A short vehicle's re-centring moves the view nearer instead.
  EXPECT_EQ(nearest_vehicle(Pose2(10.0, 0.0, 0.0), ob, van, {2.9}, 4.0), -1);
}

}  // namespace
}  // namespace parkmap
