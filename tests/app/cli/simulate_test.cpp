#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/io/log_open.h"
#include "core/sim/presets.h"
#include "core/sim/simulator.h"
#include "core/sim/truth.h"
#include "tests/app/cli/cli_test_helpers.h"
#include "tests/test_paths.h"

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;

int run(const Argv& argv, std::string* out_text = nullptr, std::string* err_text = nullptr) {
  std::ostringstream out, err;
  const int rc = run_cli(argv, out, err);
  if (out_text) *out_text = out.str();
  if (err_text) *err_text = err.str();
  return rc;
}

class SimulateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::binary_dir() + "/simulate_test_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  std::string dir_;
};

TEST_F(SimulateCli, WritesALogTheReadersReadAndATruthThatMatchesIt) {
  std::string out;
  ASSERT_EQ(run({"simulate", "--preset", "street", "--seed", "3", "--scans", "300", "--out",
                 path("s.log.gz"), "--truth", path("s.truth.json")},
                &out),
            kExitOk);
  EXPECT_NE(out.find("300 scans x 181 beams"), std::string::npos) << out;
  EXPECT_EQ(file_bytes(path("s.log.gz")).substr(0, 2), "\x1f\x8b");  // gzip
  const Truth truth = load_truth_file(path("s.truth.json"));
  ASSERT_EQ(truth.trajectory.size(), 300u);
  EXPECT_FALSE(truth.vehicles.empty());
  EXPECT_NEAR(truth.trajectory[0].pose.x, 0.0, 1e-9);
  EXPECT_NEAR(truth.trajectory[0].pose.theta, 0.0, 1e-9);

  // The same run in memory: the log carries its scans and odometry to the printed precision.
  SimOptions o;
  o.scans = 300;
  Simulator sim(preset_layout("street"), o, 3);
  auto log = open_log(path("s.log.gz"));
  size_t k = 0;
  while (auto rec = log->next()) {
    const auto s = sim.next();
    ASSERT_TRUE(s);
    ASSERT_EQ(rec->scan.size(), 181);
    EXPECT_NEAR(rec->scan.t_s, truth.trajectory[k].t_s, 1e-6);
    EXPECT_NEAR(rec->scan.angle_min_rad, -kPi / 2, 1e-9);
    EXPECT_NEAR(rec->scan.angle_increment_rad, deg2rad(1.0), 1e-9);
    for (int i = 0; i < 181; ++i) {
      EXPECT_EQ(rec->scan.is_valid(i), s->record.scan.is_valid(i));
      if (rec->scan.is_valid(i)) {
        EXPECT_NEAR(rec->scan.ranges_m[i], s->record.scan.ranges_m[i], 6e-4);
      }
    }
    ASSERT_TRUE(rec->odometry);
    EXPECT_NEAR(rec->odometry->pose.x, s->record.odometry->pose.x, 2e-6);
    EXPECT_NEAR(rec->odometry->pose.y, s->record.odometry->pose.y, 2e-6);
    EXPECT_NEAR(rec->odometry->pose.theta, s->record.odometry->pose.theta, 2e-6);
    EXPECT_NEAR(truth.trajectory[k].pose.x, s->truth_pose.pose.x, 1e-4);
    ++k;
  }
  EXPECT_EQ(k, 300u);
  EXPECT_EQ(log->stats().skipped, 0);
}

TEST_F(SimulateCli, NoiselessLogEndpointsLieOnTheTruthVehicles) {
  // A still scanner per scan (no motion during the sweep), so each scan has one exact pose.
  std::ofstream(path("still.json")) << R"({"motion_during_scan": false, "sensor_x_m": 0.5})";
  ASSERT_EQ(run({"simulate", "--preset", "garage", "--scans", "200", "--noiseless", "--sim-options",
                 path("still.json"), "--out", path("g.log"), "--truth", path("g.json")}),
            kExitOk);
  EXPECT_NE(file_bytes(path("g.log")).substr(0, 1), "\x1f");  // plain text without .gz
  const Truth truth = load_truth_file(path("g.json"));
  auto log = open_log(path("g.log"));
  size_t k = 0;
  int near_cars = 0;
  while (auto rec = log->next()) {
    EXPECT_NEAR(rec->scan.sensor_in_robot.x, 0.5, 1e-6);
    const Pose2 sensor = truth.trajectory[k++].pose * rec->scan.sensor_in_robot;
    for (int i = 0; i < rec->scan.size(); ++i) {
      if (!rec->scan.is_valid(i)) continue;
      const Eigen::Vector2d p = sensor.transform(rec->scan.point(i));
      for (const auto& b : truth.vehicles) {
        const Eigen::Vector2d l = b.pose.inverse_transform(p);
        const double out =
            std::max(std::abs(l.x()) - 0.5 * b.length_m, std::abs(l.y()) - 0.5 * b.width_m);
        if (out > 0.02) continue;  // another surface (cars, pillars keep >= 5 cm away)
        ++near_cars;
        EXPECT_LE(out, 0.003);          // log precision: 1 mm ranges, 0.01 mm poses
        EXPECT_GE(out, -0.08 - 0.003);  // the rounded corners cut up to 8 cm
      }
    }
  }
  EXPECT_EQ(k, 200u);
  EXPECT_GT(near_cars, 1000);
}

TEST_F(SimulateCli, SameSeedSameBytesOtherSeedOtherBytes) {
  for (const auto& [name, seed] : {std::pair{"a5", "5"}, {"a5b", "5"}, {"a6", "6"}}) {
    ASSERT_EQ(
        run({"simulate", "--preset", "angled", "--seed", seed, "--scans", "100", "--out",
             path(std::string(name) + ".log.gz"), "--truth", path(std::string(name) + ".json")}),
        kExitOk);
  }
  EXPECT_EQ(file_bytes(path("a5.log.gz")), file_bytes(path("a5b.log.gz")));
  EXPECT_EQ(file_bytes(path("a5.json")), file_bytes(path("a5b.json")));
  EXPECT_NE(file_bytes(path("a5.log.gz")), file_bytes(path("a6.log.gz")));
  EXPECT_NE(file_bytes(path("a5.json")), file_bytes(path("a6.json")));
}

TEST_F(SimulateCli, LayoutFileDurationAndResolution) {
  std::string out;
  ASSERT_EQ(run({"simulate", "--layout",
                 test::source_dir() + "/resources/layouts/two-rows-loop.json", "--duration", "2",
                 "--resolution-deg", "0.5", "--out", path("l.log"), "--truth", path("l.json")},
                &out),
            kExitOk)
      << out;
  EXPECT_NE(out.find("75 scans x 361 beams"), std::string::npos) << out;
  auto log = open_log(path("l.log"));
  const auto rec = log->next();
  ASSERT_TRUE(rec);
  EXPECT_EQ(rec->scan.size(), 361);
  EXPECT_NEAR(rec->scan.angle_increment_rad, deg2rad(0.5), 1e-9);
}

TEST_F(SimulateCli, ListsPresetsAndWritesTheLayoutUsed) {
  std::string out;
  ASSERT_EQ(run({"simulate", "--list-presets"}, &out), kExitOk);
  for (const auto& n : preset_names()) EXPECT_NE(out.find(n), std::string::npos);
  ASSERT_EQ(run({"simulate", "--preset", "surface-lot", "--scans", "5", "--write-layout",
                 path("lot.json"), "--out", path("x.log"), "--truth", path("x.json")}),
            kExitOk);
  // The written layout reproduces the preset's run exactly.
  ASSERT_EQ(run({"simulate", "--layout", path("lot.json"), "--scans", "5", "--out", path("y.log"),
                 "--truth", path("y.json")}),
            kExitOk);
  EXPECT_EQ(file_bytes(path("x.json")), file_bytes(path("y.json")));
}

TEST_F(SimulateCli, UsageInputAndIoErrorsHaveTheirExitCodes) {
  std::string err;
  const Argv files = {"--out", path("e.log"), "--truth", path("e.json")};
  auto with_files = [&](Argv a) {
    a.insert(a.end(), files.begin(), files.end());
    return a;
  };
  EXPECT_EQ(run(with_files({"simulate"}), nullptr, &err), kExitUsage);
  EXPECT_NE(err.find("exactly one of --preset NAME and --layout FILE"), std::string::npos) << err;
  EXPECT_EQ(run(with_files({"simulate", "--preset", "garage", "--layout", "x.json"})), kExitUsage);
  EXPECT_EQ(run({"simulate", "--preset", "garage", "--out", path("e.log")}, nullptr, &err),
            kExitUsage);
  EXPECT_NE(err.find("--truth"), std::string::npos) << err;
  EXPECT_EQ(run(with_files({"simulate", "--preset", "garage", "--resolution-deg", "0.3"})),
            kExitUsage);
  EXPECT_EQ(run(with_files({"simulate", "--preset", "garage", "--scans", "0"})), kExitUsage);
  EXPECT_EQ(run(with_files({"simulate", "--preset", "garage", "--scans", "5", "--duration", "1"})),
            kExitUsage);
  EXPECT_EQ(run(with_files({"simulate", "--preset", "garage", "--seed", "-1"})), kExitUsage);

  EXPECT_EQ(run(with_files({"simulate", "--preset", "parking-deck"}), nullptr, &err),
            kExitBadInput);
  EXPECT_NE(
      err.find(
          "unknown preset 'parking-deck' (expected one of: surface-lot, garage, street, angled, "
          "campus, herringbone-vans, straight-street, multi-storey)"),
      std::string::npos)
      << err;
  std::ofstream(path("bad.json")) << R"({"rows": [{"start": [0, 0], "bays": 2, "sides": "left"}],
    "path": {"waypoints": [{"at": [0, -5]}, {"at": [9, -5]}]}})";
  EXPECT_EQ(run(with_files({"simulate", "--layout", path("bad.json")}), nullptr, &err),
            kExitBadInput);
  EXPECT_NE(err.find(path("bad.json") + ": rows[0].sides: unknown key"), std::string::npos) << err;
  EXPECT_EQ(run(with_files({"simulate", "--layout", path("missing.json")})), kExitIo);
  EXPECT_EQ(run({"simulate", "--preset", "garage", "--scans", "3", "--out",
                 path("no/such/dir/e.log"), "--truth", path("e.json")},
                nullptr, &err),
            kExitIo);
  EXPECT_NE(err.find("no/such/dir/e.log"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(path("e.json")));  // nothing written when the log failed
}

}  // namespace
}  // namespace parkmap::cli
