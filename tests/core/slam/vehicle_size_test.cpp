// A vehicle landmark's own size re-centres model-size views (core/slam/vehicle_size.h).
#include "core/slam/vehicle_size.h"

#include <gtest/gtest.h>

#include "core/geometry/angle.h"

namespace parkmap {
namespace {

LandmarkObservation one_end_view(double theta) {
  LandmarkObservation ob;
  ob.z = {10.0, 2.0, theta};
  ob.noise = Eigen::Vector3d(0.04, 0.01, 0.0001).asDiagonal();
  ob.noise_sized = Eigen::Vector3d(0.005, 0.01, 0.0001).asDiagonal();
  ob.anchor_x = 1;  // the +x end (along theta) was seen, the model length assumed
  ob.length_m = 4.5;
  ob.width_m = 1.8;
  ob.recentre = true;  // slam.use_landmark_size
  return ob;
}

// Without slam.use_landmark_size a view is never re-centred (the paper's fixed model), though
// its measured sizes still reach the landmark for the map.
TEST(VehicleSize, ViewsAreNotRecentredWithoutLandmarkSizes) {
  Landmark lm;
  lm.length_m = 5.0;
  lm.length_samples = 1;
  LandmarkObservation ob = one_end_view(0.0);
  ob.recentre = false;
  Eigen::Vector3d z;
  Eigen::Matrix3d noise;
  EXPECT_FALSE(size_corrected(ob, lm, z, noise));
  ob.length_measured = true;
  ob.length_m = 5.4;
  add_measured_size(lm, ob);
  EXPECT_EQ(lm.length_samples, 2);
  EXPECT_NEAR(lm.length_m, 5.2, 1e-12);
  EXPECT_NEAR(lm.length_m2, 0.08, 1e-12);  // (5 - 5.2)^2 + (5.4 - 5.2)^2
}

TEST(VehicleSize, ModelSizeViewsAreRecentredFromTheSeenEnd) {
  Landmark lm;
  lm.length_m = 5.0;
  lm.length_samples = 1;
  Eigen::Vector3d z;
  Eigen::Matrix3d noise;
  // Axis along x: the seen end is at 10 + 2.25; a 5 m car has its centre 2.5 behind it.
  ASSERT_TRUE(size_corrected(one_end_view(0.0), lm, z, noise));
  EXPECT_NEAR(z.x(), 9.75, 1e-12);
  EXPECT_NEAR(z.y(), 2.0, 1e-12);
  EXPECT_EQ(noise, one_end_view(0.0).noise_sized);
  // Axis along y: the shift turns with it.
  ASSERT_TRUE(size_corrected(one_end_view(kPi / 2), lm, z, noise));
  EXPECT_NEAR(z.x(), 10.0, 1e-12);
  EXPECT_NEAR(z.y(), 1.75, 1e-12);
}

TEST(VehicleSize, NoChangeWithoutASizeOrWithAMeasuredOne) {
  Landmark lm;
  Eigen::Vector3d z;
  Eigen::Matrix3d noise;
  EXPECT_FALSE(size_corrected(one_end_view(0.0), lm, z, noise));  // no size yet
  lm.length_m = 5.0;
  lm.length_samples = 1;
  LandmarkObservation measured = one_end_view(0.0);
  measured.length_measured = true;
  EXPECT_FALSE(size_corrected(measured, lm, z, noise));
  LandmarkObservation no_end = one_end_view(0.0);
  no_end.anchor_x = 0;
  EXPECT_FALSE(size_corrected(no_end, lm, z, noise));
}

TEST(VehicleSize, LandmarksAverageTheirMeasuredSizes) {
  Landmark lm;
  LandmarkObservation ob = one_end_view(0.0);
  add_measured_size(lm, ob);  // model size: not a measurement
  EXPECT_EQ(lm.length_samples, 0);
  ob.length_measured = true;
  ob.length_m = 4.0;
  add_measured_size(lm, ob);
  ob.length_m = 5.0;
  add_measured_size(lm, ob);
  EXPECT_EQ(lm.length_samples, 2);
  EXPECT_NEAR(lm.length_m, 4.5, 1e-12);
  EXPECT_EQ(lm.width_samples, 0);
}

}  // namespace
}  // namespace parkmap
