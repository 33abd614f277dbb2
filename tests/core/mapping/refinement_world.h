#pragma once
// The refinement tests' synthetic world (tests/core/mapping/map_refinement*_test.cpp): a 40 m x
// 20 m loop driven twice round a block of cars with known truth, its odometry, observations and
// the drifted start FastSLAM would hand over.
#include <cmath>
#include <random>
#include <vector>

#include "core/geometry/angle.h"
#include "core/mapping/map_refinement.h"

namespace parkmap::test {

// A 40 m x 20 m rectangular loop driven twice around a block of cars, one step per metre.
inline std::vector<Pose2> truth_path() {
  std::vector<Pose2> path;
  const double w = 40.0, h = 20.0;
  for (int lap = 0; lap < 2; ++lap) {
    for (int i = 0; i < 40; ++i) path.push_back({double(i), 0.0, 0.0});
    for (int i = 0; i < 20; ++i) path.push_back({w, double(i), kPi / 2});
    for (int i = 0; i < 40; ++i) path.push_back({w - i, h, kPi});
    for (int i = 0; i < 20; ++i) path.push_back({0.0, h - i, -kPi / 2});
  }
  return path;
}

// Cars parked on both sides of the loop's edges, axes across the aisle or along it.
inline std::vector<Pose2> truth_cars() {
  std::vector<Pose2> cars;
  for (int i = 0; i < 7; ++i) {
    cars.push_back({3.0 + 5.0 * i, 4.0, kPi / 2});
    cars.push_back({3.0 + 5.0 * i, -4.0, kPi / 2});
    cars.push_back({3.0 + 5.0 * i, 16.0, kPi / 2});
  }
  for (int i = 0; i < 3; ++i) cars.push_back({44.0, 3.0 + 6.0 * i, kPi / 2 - 0.3});
  return cars;
}

struct World {
  std::vector<RefinementStep> steps;
  std::vector<Pose2> truth, drifted, cars, drifted_cars;
};

// Odometry with a heading bias of `bias_rad` per metre (and no other error) and exact
// observations of every car within 12 m. The initial guess is what FastSLAM hands over: a path
// off the truth by a slowly varying error (up to 0.3 m and 0.6 deg, the opposite way on the
// second lap than on the first, as after a loop closure that moved the current pose only) and
// each car placed from the pose that first saw it.
inline World make_world(double bias_rad, bool link_odometry = true, double scale_error = 0.0) {
  World w;
  w.truth = truth_path();
  w.cars = truth_cars();
  const Pose2 sensor_in_robot(0.5, 0.0, 0.0);
  Pose2 dr = w.truth[0];
  w.drifted_cars.assign(w.cars.size(), Pose2());
  std::vector<bool> placed(w.cars.size(), false);
  const double n = static_cast<double>(w.truth.size());
  for (size_t i = 0; i < w.truth.size(); ++i) {
    if (i > 0) {
      Pose2 d = w.truth[i - 1].between(w.truth[i]);
      d.theta += bias_rad * std::hypot(d.x, d.y);
      d.x *= 1.0 + scale_error;
      d.y *= 1.0 + scale_error;
      dr = dr * d;
    }
    const double a = 4.0 * kPi * static_cast<double>(i) / n;
    w.drifted.push_back(w.truth[i] * Pose2(0.15 * std::sin(a), 0.15 * (std::cos(a) - 1.0),
                                           deg2rad(0.3) * std::sin(a)));
    RefinementStep s;
    s.scan = static_cast<int64_t>(3 * i);
    s.odometry = dr;
    s.linked = link_odometry && i > 0;
    if (!link_odometry) s.odometry.reset();
    s.sensor_in_robot = sensor_in_robot;
    const Pose2 sensor = w.truth[i] * sensor_in_robot;
    for (size_t j = 0; j < w.cars.size(); ++j) {
      if ((w.cars[j].translation() - sensor.translation()).norm() > 12.0) continue;
      const Pose2 local = sensor.between(w.cars[j]);
      RefinementObservation ob;
      ob.z = {local.x, local.y, normalize_axis(local.theta)};
      ob.noise = Eigen::Vector3d(0.1 * 0.1, 0.1 * 0.1, 0.01 * 0.01).asDiagonal();
      s.observations.push_back(ob);
      if (!placed[j]) {
        w.drifted_cars[j] = (w.drifted[i] * sensor_in_robot) * local;
        w.drifted_cars[j].theta = normalize_axis(w.drifted_cars[j].theta);
        placed[j] = true;
      }
    }
    w.steps.push_back(std::move(s));
  }
  return w;
}

// The refinement reads shared, immutable steps (what a Pipeline keeps).
inline RefinementSteps shared(const std::vector<RefinementStep>& steps) {
  RefinementSteps out;
  for (const RefinementStep& s : steps) out.push_back(std::make_shared<const RefinementStep>(s));
  return out;
}

inline double rmse(const std::vector<Pose2>& a, const std::vector<Pose2>& b) {
  double s = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
    s += (a[i].translation() - b[i].translation()).squaredNorm();
  return std::sqrt(s / static_cast<double>(a.size()));
}

inline double worst_axis_error(const std::vector<Pose2>& a, const std::vector<Pose2>& b) {
  double e = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
    e = std::max(e, std::abs(axis_diff(a[i].theta, b[i].theta)));
  return e;
}

inline SlamOptions slam_options() {
  SlamOptions o;
  o.odom_noise_trans_per_m = 0.02;
  o.odom_noise_rot_per_rad = 0.03;
  o.odom_noise_rot_per_m = 0.005;
  return o;
}

}  // namespace parkmap::test
