#include "core/slam/fast_slam.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/slam/synthetic_world_helpers.h"

namespace parkmap {
namespace {

using test::SyntheticOptions;
using test::SyntheticWorld;

struct RunResult {
  double slam_rmse_m = 0.0;
  double odom_rmse_m = 0.0;
  double landmark_rmse_m = 0.0;  // best particle, landmarks matched to their true vehicle
  double landmark_axis_err_rad = 0.0;
  int landmarks = 0;  // in the best particle
  int matched = 0;    // of them within 0.5 m of a true vehicle
  int spurious_created = 0;
  FastSlam slam;
};

RunResult run(const SyntheticWorld& w, const SlamOptions& so, bool use_odometry = true) {
  RunResult r{0, 0, 0, 0, 0, 0, 0, FastSlam(so)};
  double se = 0.0, so_e = 0.0;
  for (size_t k = 0; k < w.steps.size(); ++k) {
    const auto& st = w.steps[k];
    if (k > 0) {
      if (use_odometry) {
        r.slam.predict(w.steps[k - 1].odometry.between(st.odometry));
      } else {
        r.slam.predict(std::nullopt);
      }
    }
    r.slam.update(st.observations, test::empty_scan(st.t_s));
    const Pose2 m = r.slam.mean_pose();
    se += std::pow(m.x - st.truth.x, 2) + std::pow(m.y - st.truth.y, 2);
    so_e += std::pow(st.odometry.x - st.truth.x, 2) + std::pow(st.odometry.y - st.truth.y, 2);
  }
  r.slam_rmse_m = std::sqrt(se / w.steps.size());
  r.odom_rmse_m = std::sqrt(so_e / w.steps.size());
  double le = 0.0, ae = 0.0;
  r.slam.best().landmarks.for_each([&](const LandmarkKey&, const Landmark& lm) {
    ++r.landmarks;
    for (const auto& v : w.vehicles) {
      const double d = std::hypot(lm.mean.x() - v.x, lm.mean.y() - v.y);
      if (d < 0.5) {
        ++r.matched;
        le += d * d;
        ae += std::pow(axis_diff(lm.mean.z(), v.theta), 2);
        break;
      }
    }
  });
  if (r.matched > 0) {
    r.landmark_rmse_m = std::sqrt(le / r.matched);
    r.landmark_axis_err_rad = std::sqrt(ae / r.matched);
  }
  return r;
}

TEST(FastSlam, ExactOdometryAndObservationsReproduceTheTruth) {
  SyntheticOptions o;
  o.obs_sigma_xy_m = 0.0;
  o.obs_sigma_theta_rad = 0.0;
  o.odom_scale_error = o.odom_yaw_bias_rad_per_m = 0.0;
  o.odom_sigma_per_sqrt_m = o.odom_rot_sigma_per_sqrt_m = 0.0;
  o.detection_prob = 1.0;
  const SyntheticWorld w = test::make_synthetic_world(o);
  SlamOptions so;
  so.particles = 1;
  so.odom_noise_trans_per_m = so.odom_noise_rot_per_rad = so.odom_noise_rot_per_m = 0.0;
  const RunResult r = run(w, so);
  EXPECT_LT(r.slam_rmse_m, 1e-9);
  // Every vehicle that was in view became one landmark at its exact pose.
  EXPECT_GT(r.landmarks, 30);
  EXPECT_EQ(r.matched, r.landmarks);
  EXPECT_LT(r.landmark_rmse_m, 1e-9);
}

TEST(FastSlam, CorrectsDriftingOdometryAroundALoop) {
  SyntheticOptions o;
  o.laps = 2;
  o.odom_scale_error = 0.03;  // a poor odometer, and a filter told so
  o.odom_yaw_bias_rad_per_m = 0.002;
  const SyntheticWorld w = test::make_synthetic_world(o);
  SlamOptions so;  // 100 particles
  so.odom_noise_trans_per_m = 0.05;
  so.odom_noise_rot_per_m = 0.01;
  so.obs_sigma_xy_m = o.obs_sigma_xy_m;
  so.obs_sigma_xy_per_m = 0.0;
  so.obs_sigma_theta_rad = o.obs_sigma_theta_rad;
  const RunResult r = run(w, so);
  // The odometry drifts by metres over two laps.
  EXPECT_GT(r.odom_rmse_m, 1.0);
  EXPECT_LT(r.slam_rmse_m, 0.2);
  EXPECT_LT(r.slam_rmse_m * 3.0, r.odom_rmse_m);
  EXPECT_LT(r.landmark_rmse_m, 0.2);
  EXPECT_LT(r.landmark_axis_err_rad, deg2rad(3.0));
  // One landmark per vehicle seen: duplicates would show up as unmatched landmarks.
  EXPECT_GE(r.matched, static_cast<int>(w.vehicles.size()) - 4);
  EXPECT_LE(r.landmarks, r.matched + 2);
}

TEST(FastSlam, NegativeEvidenceRemovesOneOffPhantomsAndKeepsCars) {
  SyntheticOptions o;
  o.phantom_every_steps = 60;  // one phantom every 15 m of the drive, 8-12 m ahead of it
  const SyntheticWorld w = test::make_synthetic_world(o);
  int phantoms = 0;
  for (const auto& st : w.steps) {
    for (int t : st.truth_index) phantoms += t < 0 ? 1 : 0;
  }
  ASSERT_GE(phantoms, 5);
  SlamOptions so;
  so.obs_sigma_xy_m = o.obs_sigma_xy_m;
  so.obs_sigma_xy_per_m = 0.0;
  so.obs_sigma_theta_rad = o.obs_sigma_theta_rad;
  const RunResult r = run(w, so);
  // Phantoms placed on the drive are approached in view and never seen again: removed. (Ones
  // in a corner may leave the field of view first: allow two.)
  EXPECT_LE(r.landmarks - r.matched, 2) << phantoms << " phantoms";
  EXPECT_GE(r.matched, static_cast<int>(w.vehicles.size()) - 4);

  // Without negative evidence they all stay.
  so.missed_detection_log_odds = 0.0;
  const RunResult keep = run(w, so);
  EXPECT_EQ(keep.landmarks - keep.matched, phantoms);
}

// Evidence (section 2, "by making more observations ... wrongly made vehicle hypotheses can be
// removed"): a landmark observed again gains log-odds at any range the scan reaches; a missed one
// loses log-odds only inside evidence_range_m; one beyond it keeps its evidence.
TEST(FastSlam, HitsCountToTheScansRangeAndMissesOnlyWithinTheEvidenceRange) {
  SlamOptions so;
  so.particles = 1;
  so.odom_noise_trans_per_m = 0.0;
  so.odom_noise_rot_per_rad = 0.0;
  so.odom_noise_rot_per_m = 0.0;
  so.update_distance_m = 0.0;
  FastSlam slam(so);
  // World vehicles (the robot starts at the origin heading +x and drives 1 m per step).
  const std::vector<Eigen::Vector2d> world = {{25.0, 4.0}, {25.0, -4.0}, {10.0, 3.0}};
  auto observe = [&](double robot_x, const std::vector<int>& which) {
    std::vector<LandmarkObservation> obs;
    for (int i : which) {
      LandmarkObservation o;
      o.z = Eigen::Vector3d(world[i].x() - robot_x, world[i].y(), 0.0);
      o.noise = Eigen::Vector3d(0.01, 0.01, 0.001).asDiagonal();
      o.support = 0.5;
      obs.push_back(o);
    }
    return obs;
  };
  auto log_odds_near = [&](const Eigen::Vector2d& at) {
    double lo = -1e9;
    slam.best().landmarks.for_each([&](const LandmarkKey&, const Landmark& lm) {
      if ((lm.mean.head<2>() - at).norm() < 0.5) lo = lm.log_odds;
    });
    return lo;
  };
  slam.update(observe(0.0, {0, 1, 2}), test::empty_scan(0.0));
  const double seen0 = log_odds_near(world[0]), far0 = log_odds_near(world[1]),
               near0 = log_odds_near(world[2]);
  ASSERT_GT(seen0, -1e9);
  ASSERT_GT(far0, -1e9);
  ASSERT_GT(near0, -1e9);
  // Two more metres: vehicle 0 is seen again at 23 m, vehicle 1 (23 m away) and vehicle 2
  // (8 m away, in view, nothing in front of it) are not.
  for (int k = 1; k <= 2; ++k) {
    slam.predict(Pose2(1.0, 0.0, 0.0));
    slam.update(observe(k, {0}), test::empty_scan(k));
  }
  EXPECT_DOUBLE_EQ(log_odds_near(world[0]),
                   std::min(so.max_log_odds, seen0 + 2.0 * so.hit_log_odds));
  EXPECT_DOUBLE_EQ(log_odds_near(world[1]), far0);
  EXPECT_DOUBLE_EQ(log_odds_near(world[2]), near0 + 2.0 * so.missed_detection_log_odds);
}

TEST(FastSlam, SameSeedSameResultOtherSeedOtherResult) {
  SyntheticOptions o;
  const SyntheticWorld w = test::make_synthetic_world(o);
  SlamOptions so;
  so.particles = 20;
  const RunResult a = run(w, so), b = run(w, so);
  EXPECT_EQ(a.slam.mean_pose().x, b.slam.mean_pose().x);
  EXPECT_EQ(a.slam.mean_pose().y, b.slam.mean_pose().y);
  so.seed = 2;
  const RunResult c = run(w, so);
  EXPECT_NE(a.slam.mean_pose().x, c.slam.mean_pose().x);
}

TEST(FastSlam, ParticlesShareLandmarkStorage) {
  SyntheticOptions o;
  const SyntheticWorld w = test::make_synthetic_world(o);
  SlamOptions so;
  const RunResult r = run(w, so);
  std::vector<const LandmarkMap*> maps;
  size_t total = 0;
  for (const auto& p : r.slam.particles()) {
    maps.push_back(&p.landmarks);
    total += p.landmarks.size();
  }
  const size_t distinct = LandmarkMap::distinct_nodes(maps);
  // 100 particles with ~60 landmarks each would be ~6000 nodes unshared.
  EXPECT_GT(total, 3000u);
  EXPECT_LT(distinct * 4, total) << distinct << " distinct of " << total;
}

TEST(FastSlam, LaserOnlyModeTracksWithARandomWalk) {
  SyntheticOptions o;
  o.step_m = 0.05;  // a slow drive: 5 cm per scan, well inside the random walk's spread
  o.detection_prob = 1.0;
  const SyntheticWorld w = test::make_synthetic_world(o);
  SlamOptions so;
  so.random_walk_trans_m = 0.05;
  so.random_walk_rot_rad = 0.01;
  so.obs_sigma_xy_m = o.obs_sigma_xy_m;
  so.obs_sigma_xy_per_m = 0.0;
  so.obs_sigma_theta_rad = o.obs_sigma_theta_rad;
  const RunResult r = run(w, so, /*use_odometry=*/false);
  EXPECT_LT(r.slam_rmse_m, 0.5);
}

}  // namespace
}  // namespace parkmap
