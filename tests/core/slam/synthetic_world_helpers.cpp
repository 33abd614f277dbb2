#include "tests/core/slam/synthetic_world_helpers.h"

#include <cmath>
#include <random>

namespace parkmap::test {
namespace {

// The drive: a rounded rectangle (straights 40 m and 16 m, corner radius 4 m) by arc length.
struct Loop {
  double a = 40.0, b = 16.0, r = 4.0;
  double length() const { return 2 * (a - 2 * r) + 2 * (b - 2 * r) + 2 * kPi * r; }
  Pose2 at(double s) const {
    s = std::fmod(s, length());
    const double sa = a - 2 * r, sb = b - 2 * r, q = kPi * r / 2;
    // Start at (0, 0) heading +x along the bottom straight; the loop turns left.
    struct Piece {
      double len;
      bool arc;
    };
    const Piece pieces[] = {{sa, false}, {q, true}, {sb, false}, {q, true},
                            {sa, false}, {q, true}, {sb, false}, {q, true}};
    Pose2 p(0.0, 0.0, 0.0);
    for (const auto& pc : pieces) {
      const double d = std::min(s, pc.len);
      if (pc.arc) {
        const double phi = d / r;
        p = p * Pose2(r * std::sin(phi), r * (1 - std::cos(phi)), phi);
      } else {
        p = p * Pose2(d, 0.0, 0.0);
      }
      s -= d;
      if (s <= 0.0) break;
    }
    return p;
  }
};

}  // namespace

Eigen::Matrix3d observation_noise(const SyntheticOptions& o) {
  return Eigen::Vector3d(o.obs_sigma_xy_m * o.obs_sigma_xy_m, o.obs_sigma_xy_m * o.obs_sigma_xy_m,
                         o.obs_sigma_theta_rad * o.obs_sigma_theta_rad)
      .asDiagonal();
}

LaserScan empty_scan(double t_s) {
  LaserScan s;
  s.t_s = t_s;
  s.angle_min_rad = -kPi / 2;
  s.angle_increment_rad = kPi / 180.0;
  s.max_range_m = 30.0;
  s.ranges_m.assign(181, 30.0f);
  s.mark_valid_by_range();
  return s;
}

SyntheticWorld make_synthetic_world(const SyntheticOptions& o) {
  SyntheticWorld w;
  const Loop loop;
  // The drive spans x in [-4, 36], y in [0, 16]. Perpendicular cars every 2.8 m, 5 m outside
  // the long straights and the short sides, and a row inside, 6 m up from the bottom straight.
  for (double x = 2.0; x <= 38.0; x += 2.8) {
    w.vehicles.emplace_back(x, -5.0, normalize_axis(kPi / 2));
    w.vehicles.emplace_back(x, 21.0, normalize_axis(kPi / 2));
    if (x > 6.0 && x < 34.0) w.vehicles.emplace_back(x, 6.0, normalize_axis(kPi / 2));
  }
  for (double y = 2.0; y <= 14.0; y += 2.8) {
    w.vehicles.emplace_back(-9.0, y, 0.0);
    w.vehicles.emplace_back(41.0, y, 0.0);
  }
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const int steps = static_cast<int>(o.laps * loop.length() / o.step_m);
  Pose2 odom;
  Pose2 prev_truth = loop.at(0.0);
  const Eigen::Matrix3d noise = observation_noise(o);
  for (int k = 0; k < steps; ++k) {
    SyntheticStep st;
    st.t_s = 0.1 * k;
    st.truth = loop.at(k * o.step_m);
    if (k > 0) {
      const Pose2 d = prev_truth.between(st.truth);
      const double dist = std::hypot(d.x, d.y);
      const double dx =
          d.x * (1 + o.odom_scale_error) + o.odom_sigma_per_sqrt_m * std::sqrt(dist) * n01(rng);
      const double dy = d.y + o.odom_sigma_per_sqrt_m * std::sqrt(dist) * n01(rng);
      const double dth = d.theta + o.odom_yaw_bias_rad_per_m * dist +
                         o.odom_rot_sigma_per_sqrt_m * std::sqrt(dist) * n01(rng);
      odom = odom * Pose2(dx, dy, dth);
    }
    st.odometry = odom;
    prev_truth = st.truth;
    for (size_t i = 0; i < w.vehicles.size(); ++i) {
      const Pose2 rel = st.truth.between(w.vehicles[i]);
      const double range = std::hypot(rel.x, rel.y);
      if (range > o.view_range_m || rel.x < 1.0 || u01(rng) > o.detection_prob) continue;
      LandmarkObservation ob;
      ob.z = {rel.x + o.obs_sigma_xy_m * n01(rng), rel.y + o.obs_sigma_xy_m * n01(rng),
              normalize_axis(rel.theta + o.obs_sigma_theta_rad * n01(rng))};
      ob.noise = noise;
      ob.support = 0.8;
      st.observations.push_back(ob);
      st.truth_index.push_back(static_cast<int>(i));
    }
    if (o.phantom_every_steps > 0 && k % o.phantom_every_steps == o.phantom_every_steps / 2) {
      LandmarkObservation ob;  // a one-off phantom 8-12 m ahead, in the open
      ob.z = {8.0 + 4.0 * u01(rng), -1.0 + 2.0 * u01(rng), normalize_axis(kPi * u01(rng))};
      ob.noise = noise;
      ob.support = 0.4;
      st.observations.push_back(ob);
      st.truth_index.push_back(-1);
    }
    w.steps.push_back(std::move(st));
  }
  return w;
}

}  // namespace parkmap::test
