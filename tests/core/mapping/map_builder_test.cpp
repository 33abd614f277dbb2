#include "core/mapping/map_builder.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/angle.h"
#include "core/slam/landmark_index.h"

namespace parkmap {
namespace {

Landmark vehicle(int id, double x, double y, double theta, double var, int observations = 5) {
  Landmark lm;
  lm.id = id;
  lm.mean = {x, y, theta};
  lm.cov = Eigen::Vector3d(var, var, var * 0.1).asDiagonal();
  lm.observations = observations;
  lm.first_seen_s = 1.0 * id;
  lm.last_seen_s = 10.0 + id;
  lm.support = 0.1 * id;
  return lm;
}

void add(Particle& p, const Landmark& lm) {
  p.landmarks.assign(landmark_key(lm.mean, lm.id, 8.0), lm);
}

Particle particle(double weight) {
  Particle p;
  p.log_weight = std::log(weight);
  return p;
}

MappingOptions options() {
  MappingOptions o;
  o.min_group_weight = 0.0;
  o.min_observations = 1;
  return o;
}

TEST(MapBuilder, GroupEstimatesAreCombinedByWeight) {
  Particle a = particle(0.75), b = particle(0.25);
  add(a, vehicle(1, 10.0, 0.0, deg2rad(89.0), 0.01));
  add(b, vehicle(1, 10.4, 0.4, deg2rad(-89.0), 0.03));
  const auto merged = merge_particle_hypotheses({a, b}, LandmarkShape{}, options());
  ASSERT_EQ(merged.size(), 1u);
  const MergedLandmark& m = merged[0];
  EXPECT_EQ(m.id, 1);
  EXPECT_NEAR(m.weight, 1.0, 1e-12);
  EXPECT_EQ(m.particles, 2);
  EXPECT_NEAR(m.mean.x(), 10.1, 1e-12);
  EXPECT_NEAR(m.mean.y(), 0.1, 1e-12);
  // 89 and -89 deg are 2 deg apart modulo 180: the weighted axis lies near 89.5 deg, not 44.
  EXPECT_NEAR(rad2deg(axis_diff(m.mean.z(), deg2rad(89.5))), 0.0, 0.01);
  // cov = sum w (P + d d^T): x: 0.75 (0.01 + 0.01) + 0.25 (0.03 + 0.09) = 0.045
  EXPECT_NEAR(m.cov(0, 0), 0.75 * (0.01 + 0.01) + 0.25 * (0.03 + 0.09), 1e-12);
  EXPECT_NEAR(m.cov(0, 1), 0.75 * 0.01 + 0.25 * 0.09, 1e-12);
  EXPECT_EQ(m.observations, 5);
  EXPECT_DOUBLE_EQ(m.first_seen_s, 1.0);
}

TEST(MapBuilder, TheMostLikelyOfConflictingAssociationsWins) {
  // The same car started as landmark 1 in some particles and as landmark 2 in others.
  Particle a = particle(0.6), b = particle(0.4);
  add(a, vehicle(1, 5.0, 5.0, 0.0, 0.01));
  add(b, vehicle(2, 5.2, 5.0, 0.0, 0.01));
  add(a, vehicle(3, 20.0, 5.0, 0.0, 0.01));  // a second car only particle a knows
  add(b, vehicle(3, 20.0, 5.1, 0.0, 0.01));
  const auto merged = merge_particle_hypotheses({a, b}, LandmarkShape{}, options());
  ASSERT_EQ(merged.size(), 2u);
  EXPECT_EQ(merged[0].id, 1);
  EXPECT_NEAR(merged[0].weight, 0.6, 1e-12);
  EXPECT_EQ(merged[1].id, 3);
  // Swap the weights: now landmark 2 is the vehicle.
  a.log_weight = std::log(0.4);
  b.log_weight = std::log(0.6);
  const auto swapped = merge_particle_hypotheses({a, b}, LandmarkShape{}, options());
  ASSERT_EQ(swapped.size(), 2u);
  EXPECT_EQ(swapped[0].id, 2);
}

TEST(MapBuilder, LightOrYoungGroupsAreLeftOut) {
  Particle a = particle(0.8), b = particle(0.2);
  add(a, vehicle(1, 0.0, 10.0, 0.0, 0.01, 5));
  add(b, vehicle(2, 30.0, 10.0, 0.0, 0.01, 5));  // only in a light particle
  add(a, vehicle(3, 60.0, 10.0, 0.0, 0.01, 1));  // seen once
  MappingOptions o = options();
  o.min_group_weight = 0.3;
  o.min_observations = 2;
  const auto merged = merge_particle_hypotheses({a, b}, LandmarkShape{}, o);
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_EQ(merged[0].id, 1);
}

TEST(MapBuilder, ConfirmationsBetweenUpdatesCountTowardsMinObservations) {
  Particle a = particle(1.0);
  add(a, vehicle(3, 60.0, 10.0, 0.0, 0.01, 1));  // one update step saw it
  add(a, vehicle(4, 90.0, 10.0, 0.0, 0.01, 1));
  MappingOptions o = options();
  o.min_observations = 2;
  o.confirmations_per_observation = 2;
  Confirmations c;
  c.add(std::vector<int>{3, 4});
  c.add(std::vector<int>{3});  // 3: two scans between updates (one observation), 4: one
  const auto merged = merge_particle_hypotheses({a}, LandmarkShape{}, o, &c);
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_EQ(merged[0].id, 3);
  EXPECT_EQ(merged[0].observations, 1);  // the filter's count, as before
  EXPECT_TRUE(merge_particle_hypotheses({a}, LandmarkShape{}, o).empty());
  o.confirmations_per_observation = 0;  // off
  EXPECT_TRUE(merge_particle_hypotheses({a}, LandmarkShape{}, o, &c).empty());
}

TEST(MapBuilder, SharedMapVersionsCountOnceWithTheirSummedWeight) {
  Particle a = particle(0.25);
  add(a, vehicle(1, 0.0, 0.0, 0.0, 0.01));
  std::vector<Particle> ps(4, a);  // four resampled copies sharing one tree
  const auto merged = merge_particle_hypotheses(ps, LandmarkShape{}, options());
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_NEAR(merged[0].weight, 1.0, 1e-12);
  EXPECT_EQ(merged[0].particles, 1);  // one distinct map
  EXPECT_NEAR(merged[0].cov(0, 0), 0.01, 1e-15);
}

TEST(MapBuilder, MapVehiclesKeepIdsPoseAndCovariance) {
  MergedLandmark m;
  m.id = 42;
  m.mean = {1.0, 2.0, deg2rad(100.0)};
  m.cov = Eigen::Matrix3d::Identity() * 0.02;
  m.observations = 7;
  m.support = 0.8;
  VehicleModelOptions v;
  const auto vehicles = to_map_vehicles({m}, v);
  ASSERT_EQ(vehicles.size(), 1u);
  EXPECT_EQ(vehicles[0].id, 42);
  EXPECT_NEAR(vehicles[0].pose.theta, deg2rad(-80.0), 1e-12);  // (-pi/2, pi/2]
  EXPECT_DOUBLE_EQ(vehicles[0].length_m, v.length_m);
  EXPECT_EQ(vehicles[0].observations, 7);
  EXPECT_DOUBLE_EQ(vehicles[0].cov(1, 1), 0.02);
}

}  // namespace
}  // namespace parkmap
