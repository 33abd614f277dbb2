// The pipeline end to end on short cuts of the real logs in ../shared/data (no vehicles there,
// laser-only or with odometry): no error, and well-formed output (one finite pose per scan,
// the map's vehicles finite with positive sizes).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/io/log_open.h"
#include "core/mapping/trajectory_ate.h"
#include "core/pipeline/pipeline.h"
#include "tests/test_paths.h"

namespace parkmap {
namespace {

class RealLog : public ::testing::TestWithParam<std::string> {};

TEST_P(RealLog, RunsEndToEndOnTheFirst200Scans) {
  PARKMAP_REAL_DATA(path, GetParam());
  auto source = open_log(path);
  Params params;
  params.slam.particles = 30;
  Pipeline pipeline(params);
  int scans = 0;
  while (scans < 200) {
    auto r = source->next();
    if (!r) break;
    const auto frame = pipeline.step(r->scan, r->odometry);
    ASSERT_TRUE(frame);
    ASSERT_TRUE(std::isfinite(frame->mean_pose.x) && std::isfinite(frame->mean_pose.y) &&
                std::isfinite(frame->mean_pose.theta));
    ++scans;
  }
  ASSERT_EQ(scans, 200) << "the log has fewer than 200 scans";
  const VehicleMap map = pipeline.build_map(GetParam());
  EXPECT_EQ(map.source_scans, 200);
  ASSERT_EQ(map.trajectory.size(), 200u);
  for (size_t i = 1; i < map.trajectory.size(); ++i) {
    EXPECT_GE(map.trajectory[i].t_s, map.trajectory[i - 1].t_s);
    EXPECT_TRUE(std::isfinite(map.trajectory[i].pose.x) && std::isfinite(map.trajectory[i].pose.y));
  }
  for (const MapVehicle& v : map.vehicles) {
    EXPECT_TRUE(std::isfinite(v.pose.x) && std::isfinite(v.pose.y) && std::isfinite(v.pose.theta));
    EXPECT_GT(v.length_m, 0.0);
    EXPECT_GT(v.width_m, 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(SharedData, RealLog,
                         ::testing::Values("carmen/intel-corrected.log.gz",
                                           "carmen/aces-corrected.log.gz",
                                           "victoria_park/victoria_park_ascii.zip"),
                         [](const auto& info) {
                           std::string n = info.param.substr(0, info.param.find('-'));
                           n = n.substr(n.find('/') + 1);
                           for (char& c : n)
                             c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return n;
                         });

// Mapping must not make a correct path worse: with the log's own corrected poses as odometry,
// the run's trajectory stays within 0.1 m (ATE) of them. On intel, an office, every "vehicle"
// is structure (29 of them before the map-level audit, whose observations moved the path by
// 0.13 m ATE); the audit drops those its rays cross (core/mapping/map_audit.h).
class ExactOdometry : public ::testing::TestWithParam<std::string> {};

TEST_P(ExactOdometry, LeavesTheCorrectedPathWithin10Centimetres) {
  PARKMAP_REAL_DATA(path, GetParam());
  auto source = open_log(path);
  Pipeline pipeline(Params{});
  Trajectory reference;
  while (auto r = source->next()) {
    if (!r->reference) continue;
    reference.push_back({r->scan.t_s, *r->reference});
    ASSERT_TRUE(pipeline.step(r->scan, Odometry{r->scan.t_s, *r->reference}));
  }
  const VehicleMap map = pipeline.build_map(GetParam());
  const TrajectoryAte ate = trajectory_ate(match_by_time(map.trajectory, reference, 0.01));
  EXPECT_EQ(ate.pairs, static_cast<int>(reference.size()));
  EXPECT_LT(ate.ate_m, 0.1) << "max " << ate.max_m << " m";
}

INSTANTIATE_TEST_SUITE_P(SharedData, ExactOdometry,
                         ::testing::Values("carmen/intel-corrected.log.gz",
                                           "carmen/aces-corrected.log.gz"),
                         [](const auto& info) {
                           const std::string& p = info.param;
                           return p.substr(p.find('/') + 1, p.find('-') - p.find('/') - 1);
                         });

}  // namespace
}  // namespace parkmap
