#include "core/sim/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/geometry/segment.h"
#include "core/io/diagnostic.h"
#include "core/sim/drive.h"
#include "core/sim/presets.h"
#include "core/sim/visibility.h"

namespace parkmap {
namespace {

SimOptions short_run(int scans) {
  SimOptions o;
  o.scans = scans;
  return o;
}

// Distance from p to the nearest surface of the scene (outlines, walls, kerbs, circles), and
// the car whose outline is nearest (-1 when something else is nearer).
double distance_to_scene(const Scene& s, const Eigen::Vector2d& p, int* car = nullptr) {
  double best = std::numeric_limits<double>::infinity();
  if (car) *car = -1;
  for (size_t c = 0; c < s.cars.size(); ++c) {
    const Polygon& o = s.cars[c].outline;
    for (size_t i = 0; i < o.size(); ++i) {
      const double d = point_segment_distance(p, o[i], o[(i + 1) % o.size()]);
      if (d < best) {
        best = d;
        if (car) *car = static_cast<int>(c);
      }
    }
  }
  for (const auto* lines : {&s.walls, &s.kerbs}) {
    for (const auto& l : *lines) {
      for (size_t i = 0; i + 1 < l.points.size(); ++i) {
        const double d = point_segment_distance(p, l.points[i], l.points[i + 1]);
        if (d < best) {
          best = d;
          if (car) *car = -1;
        }
      }
    }
  }
  for (const auto& c : s.circles) {
    const double d = std::abs((p - c.centre).norm() - c.radius_m);
    if (d < best) {
      best = d;
      if (car) *car = -1;
    }
  }
  return best;
}

TEST(Simulator, WorldFrameIsTheTruePoseOfTheFirstScan) {
  Simulator sim(preset_layout("street"), short_run(3), 1);
  const auto first = sim.next();
  ASSERT_TRUE(first);
  EXPECT_NEAR(first->truth_pose.pose.x, 0.0, 1e-12);
  EXPECT_NEAR(first->truth_pose.pose.y, 0.0, 1e-12);
  EXPECT_NEAR(first->truth_pose.pose.theta, 0.0, 1e-12);
  ASSERT_TRUE(first->record.odometry);
  EXPECT_EQ(first->record.odometry->pose.x, 0.0);
  EXPECT_EQ(first->record.odometry->t_s, first->record.scan.t_s);
  EXPECT_EQ(first->truth_pose.t_s, first->record.scan.t_s);
  EXPECT_FALSE(first->record.reference);
  const auto second = sim.next();
  EXPECT_NEAR(second->truth_pose.t_s - first->truth_pose.t_s, 1.0 / 75.0, 1e-12);
  EXPECT_GT(second->truth_pose.pose.x, 0.02);  // driving forward along x at ~3 m/s
  EXPECT_TRUE(sim.next());
  EXPECT_FALSE(sim.next());
}

TEST(Simulator, SameSeedSameRecordsOtherSeedOther) {
  const Layout l = preset_layout("garage");
  const SimulatedRun a = simulate(l, short_run(150), 7), b = simulate(l, short_run(150), 7);
  const SimulatedRun c = simulate(l, short_run(150), 8);
  ASSERT_EQ(a.records.size(), 150u);
  ASSERT_EQ(b.records.size(), 150u);
  bool differs = false;
  for (size_t k = 0; k < a.records.size(); ++k) {
    EXPECT_EQ(a.records[k].scan.ranges_m, b.records[k].scan.ranges_m);
    EXPECT_EQ(a.records[k].scan.valid, b.records[k].scan.valid);
    EXPECT_EQ(a.records[k].odometry->pose.x, b.records[k].odometry->pose.x);
    EXPECT_EQ(a.records[k].odometry->pose.theta, b.records[k].odometry->pose.theta);
    differs = differs || a.records[k].scan.ranges_m != c.records[k].scan.ranges_m;
  }
  EXPECT_TRUE(differs);
  ASSERT_EQ(a.truth.vehicles.size(), b.truth.vehicles.size());
  EXPECT_EQ(a.truth.trajectory.size(), 150u);
}

TEST(Simulator, NoiselessBeamEndpointsLieOnTheTruthOutlines) {
  SimOptions o = short_run(400);
  o.noiseless_scanner();
  o.motion_during_scan = false;
  o.sensor_x_m = 0.6;  // a scanner mounted ahead of the robot's origin, slightly turned
  o.sensor_theta_rad = 0.03;
  for (const auto& name : preset_names()) {
    Simulator sim(preset_layout(name), o, 2);
    const Scene& scene = sim.scene();
    const Truth truth = sim.truth_vehicles();
    int car_hits = 0, other_hits = 0;
    while (auto s = sim.next()) {
      const LaserScan& scan = s->record.scan;
      EXPECT_NEAR(scan.sensor_in_robot.x, 0.6, 1e-12);
      const Pose2 sensor = s->truth_pose.pose * scan.sensor_in_robot;
      for (int i = 0; i < scan.size(); ++i) {
        if (!scan.is_valid(i)) continue;
        const Eigen::Vector2d p = sensor.transform(scan.point(i));
        int car = -1;
        ASSERT_LT(distance_to_scene(scene, p, &car), 1e-4) << name << " beam " << i;
        if (car < 0) {
          ++other_hits;
          continue;
        }
        ++car_hits;
        // On the truth box's boundary, up to the rounding of the body's corners.
        const OrientedBox& b = truth.vehicles[static_cast<size_t>(car)];
        const Eigen::Vector2d l = b.pose.inverse_transform(p);
        const double out =
            std::max(std::abs(l.x()) - 0.5 * b.length_m, std::abs(l.y()) - 0.5 * b.width_m);
        EXPECT_LE(out, 1e-4);
        // (the outline approximates each 0.25 m corner arc by 3 chords: 15 deg half-angle)
        EXPECT_GE(out, -0.25 * (1.0 - std::cos(kPi / 12) * std::sqrt(0.5)) - 1e-3);
      }
    }
    EXPECT_GT(car_hits, 2000) << name;
    EXPECT_GT(other_hits, 500) << name;  // walls, kerbs, trees, pillars are in the scans too
  }
}

TEST(Simulator, MotionDuringTheScanDisplacesEndpointsByAtMostTheMotionOfOneScan) {
  SimOptions o = short_run(600);
  o.noiseless_scanner();
  Simulator sim(preset_layout("garage"), o, 3);  // 2.5 m/s, turns of radius 4 m
  const double v = 2.5, w = 2.5 / 4.0, period = sim.scan_period_s();
  double max_err = 0.0;
  while (auto s = sim.next()) {
    const LaserScan& scan = s->record.scan;
    for (int i = 0; i < scan.size(); ++i) {
      if (!scan.is_valid(i)) continue;
      const Eigen::Vector2d p = s->truth_pose.pose.transform(scan.point(i));
      const double err = distance_to_scene(sim.scene(), p);
      EXPECT_LE(err, period * (v + w * scan.ranges_m[i]) + 1e-4);
      max_err = std::max(max_err, err);
    }
  }
  EXPECT_GT(max_err, 0.003);  // the motion is really there
}

struct Residuals {
  double mean = 0, sd = 0;
};
Residuals stats(const std::vector<double>& z) {
  Residuals r;
  for (double x : z) r.mean += x;
  r.mean /= z.size();
  for (double x : z) r.sd += (x - r.mean) * (x - r.mean);
  r.sd = std::sqrt(r.sd / (z.size() - 1));
  return r;
}

TEST(Simulator, OdometryDriftHasTheConfiguredStatistics) {
  const SimOptions o = short_run(6000);  // defaults: 80 s, more than a lap with 4 turns
  const SimulatedRun run = simulate(preset_layout("surface-lot"), o, 11);
  std::vector<double> zt, zl, zr;
  for (size_t k = 1; k < run.records.size(); ++k) {
    const Pose2 t = run.truth.trajectory[k - 1].pose.between(run.truth.trajectory[k].pose);
    const Pose2 m = run.records[k - 1].odometry->pose.between(run.records[k].odometry->pose);
    const double d = std::hypot(t.x, t.y);
    ASSERT_GT(d, 0.0);
    const Eigen::Vector2d along(t.x / d, t.y / d), across(-along.y(), along.x());
    const Eigen::Vector2d mt(m.x, m.y);
    zt.push_back((mt.dot(along) - d * (1 + o.odom_scale_error)) / std::sqrt(d));
    zl.push_back(mt.dot(across) / std::sqrt(d));
    const double sigma = std::sqrt(o.odom_rot_sigma_per_sqrt_m * o.odom_rot_sigma_per_sqrt_m * d +
                                   o.odom_rot_sigma_per_sqrt_rad * o.odom_rot_sigma_per_sqrt_rad *
                                       std::abs(t.theta));
    zr.push_back(angle_diff(m.theta, t.theta * (1 + o.odom_rot_scale_error) +
                                         o.odom_yaw_bias_rad_per_m * d) /
                 sigma);
  }
  const Residuals rt = stats(zt), rl = stats(zl), rr = stats(zr);
  const double n = static_cast<double>(zt.size());
  EXPECT_NEAR(rt.mean, 0.0, 4 * o.odom_trans_sigma_per_sqrt_m / std::sqrt(n));
  EXPECT_NEAR(rt.sd, o.odom_trans_sigma_per_sqrt_m, 0.05 * o.odom_trans_sigma_per_sqrt_m);
  EXPECT_NEAR(rl.mean, 0.0, 4 * o.odom_lateral_sigma_per_sqrt_m / std::sqrt(n));
  EXPECT_NEAR(rl.sd, o.odom_lateral_sigma_per_sqrt_m, 0.05 * o.odom_lateral_sigma_per_sqrt_m);
  EXPECT_NEAR(rr.mean, 0.0, 4.0 / std::sqrt(n));
  EXPECT_NEAR(rr.sd, 1.0, 0.05);
  // And the drift is substantial: metres after a lap, the reason for SLAM.
  const Pose2 end_truth = run.truth.trajectory.back().pose,
              end_odom = run.records.back().odometry->pose;
  EXPECT_GT(std::hypot(end_truth.x - end_odom.x, end_truth.y - end_odom.y), 0.5);
}

TEST(Simulator, SystematicScaleErrorStretchesTheOdometryPath) {
  SimOptions o = short_run(1500);
  o.perfect_odometry();
  o.odom_scale_error = 0.05;
  const SimulatedRun run = simulate(preset_layout("angled"), o, 1);
  double truth_len = 0, odom_len = 0, theta_err = 0;
  for (size_t k = 1; k < run.records.size(); ++k) {
    const auto& a = run.truth.trajectory[k - 1].pose;
    const auto& b = run.truth.trajectory[k].pose;
    truth_len += std::hypot(b.x - a.x, b.y - a.y);
    const auto& p = run.records[k - 1].odometry->pose;
    const auto& q = run.records[k].odometry->pose;
    odom_len += std::hypot(q.x - p.x, q.y - p.y);
    theta_err = std::max(theta_err, std::abs(angle_diff(q.theta, b.theta)));
  }
  EXPECT_NEAR(odom_len / truth_len, 1.05, 1e-9);
  EXPECT_LT(theta_err, 1e-9);  // headings stay exact when only the distance scale is off
}

TEST(Simulator, RunLengthFromScansDurationOrOneLap) {
  const Layout l = preset_layout("surface-lot");
  EXPECT_EQ(Simulator(l, short_run(42), 1).total_scans(), 42);
  SimOptions d;
  d.duration_s = 2.0;
  EXPECT_EQ(Simulator(l, d, 1).total_scans(), 150);
  d.resolution_deg = 0.5;
  EXPECT_EQ(Simulator(l, d, 1).total_scans(), 75);
  const Simulator lap(l, SimOptions{}, 1);
  EXPECT_NEAR(lap.total_scans() * lap.scan_period_s(), Drive(l.path).lap_duration_s(),
              lap.scan_period_s());
  SimOptions bad;
  bad.resolution_deg = 0.3;
  EXPECT_THROW(Simulator(l, bad, 1), InputError);
}

// campus's loop is 300-600 m by design (presets.h): its lap takes 100-200 s; multi-storey's
// drive closes twice over a 614 m lap: 200-300 s.
TEST(Simulator, EveryPresetLapLasts30To60SecondsAndSeesMostCarsFromTwoSides) {
  for (const auto& name : preset_names()) {
    Simulator sim(preset_layout(name), SimOptions{}, 1);
    const double lap = sim.total_scans() * sim.scan_period_s();
    const bool campus = name == "campus", multi_storey = name == "multi-storey";
    EXPECT_GE(lap, campus ? 100.0 : multi_storey ? 200.0 : 30.0) << name;
    EXPECT_LE(lap, campus ? 200.0 : multi_storey ? 300.0 : 60.0) << name;
    const Truth truth = sim.truth_vehicles();
    std::vector<int> seen_in(truth.vehicles.size(), 0);
    while (auto s = sim.next()) {
      const auto seen = seen_vehicles(s->record.scan, s->truth_pose.pose, truth.vehicles);
      for (size_t v = 0; v < seen.size(); ++v) seen_in[v] += seen[v] ? 1 : 0;
    }
    int two_scans = 0;
    for (int n : seen_in) two_scans += n >= 2 ? 1 : 0;
    EXPECT_GE(two_scans, 0.8 * truth.vehicles.size()) << name;
  }
}

TEST(Simulator, ScanSourceStreamsTheRecords) {
  auto src = make_simulator_source(preset_layout("angled"), short_run(20), 1);
  EXPECT_EQ(src->name(), "sim:angled");
  int n = 0;
  while (auto r = src->next()) {
    EXPECT_EQ(r->scan.size(), 181);
    ++n;
  }
  EXPECT_EQ(n, 20);
  EXPECT_EQ(src->stats().records, 20);
  EXPECT_EQ(src->stats().skipped, 0);
}

}  // namespace
}  // namespace parkmap
