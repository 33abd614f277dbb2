// parkmap run --landmarks trees on a cut of Victoria Park, then parkmap eval-gps against its
// GPS (issue 10). The full-run figures are in docs/victoria_park.md.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/io/map_json.h"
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

std::string victoria_park() { return test::data_file("victoria_park/victoria_park_ascii.zip"); }

class EvalGpsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("parkmap-eval-gps-test-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    if (!fs::exists(victoria_park())) return;  // SetUp skips (or fails) each test
    // The first 1500 scans (~320 s, 100 particles): the source suggests trees.
    std::string out, err;
    run_rc_ =
        run({"run", victoria_park(), "--max-scans", "1500", "--out", dir_.string()}, &out, &err);
    run_out_ = out + err;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  void SetUp() override { PARKMAP_REAL_DATA(zip, "victoria_park/victoria_park_ascii.zip"); }
  static fs::path dir_;
  static int run_rc_;
  static std::string run_out_;
};
fs::path EvalGpsTest::dir_;
int EvalGpsTest::run_rc_ = -1;
std::string EvalGpsTest::run_out_;

TEST_F(EvalGpsTest, RunMapsTreesOnVictoriaPark) {
  ASSERT_EQ(run_rc_, kExitOk) << run_out_;
  EXPECT_NE(run_out_.find("map trees"), std::string::npos) << run_out_;
  const VehicleMap map = load_map_file((dir_ / "map.json").string());
  EXPECT_TRUE(map.vehicles.empty());
  EXPECT_GT(map.trees.size(), 40u);
  EXPECT_EQ(map.params.pipeline.landmarks, 1);
  for (const MapTree& t : map.trees) {
    EXPECT_GE(t.diameter_m, map.params.tree.min_diameter_m);
    EXPECT_LE(t.diameter_m, map.params.tree.max_diameter_m);
    EXPECT_GE(t.observations, map.params.mapping.min_observations);
  }
  EXPECT_TRUE(fs::exists(dir_ / "trajectory_odom.csv"));
}

TEST_F(EvalGpsTest, SlamBeatsDeadReckoningAgainstGps) {
  ASSERT_EQ(run_rc_, kExitOk) << run_out_;
  std::string out, err;
  ASSERT_EQ(run({"eval-gps", dir_.string(), victoria_park(), "--antenna", "3.78,0.5", "--json"},
                &out, &err),
            kExitOk)
      << err;
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["fixes"], 948);
  const int pairs = j["trajectory"]["pairs"];
  EXPECT_GT(pairs, 50);
  EXPECT_EQ(j["odometry"]["pairs"], pairs);
  const double slam = j["trajectory"]["rmse_m"], odom = j["odometry"]["rmse_m"];
  // Measured: 0.95 m against 4.81 m for dead reckoning (GPS itself jumps by metres at times).
  EXPECT_LT(slam, 1.5);
  EXPECT_GT(odom / slam, 3.0);
  EXPECT_LE(j["trajectory"]["median_m"].get<double>(), slam);
}

TEST_F(EvalGpsTest, TextOutputAndErrors) {
  ASSERT_EQ(run_rc_, kExitOk) << run_out_;
  std::string out, err;
  ASSERT_EQ(run({"eval-gps", dir_.string(), victoria_park()}, &out), kExitOk);
  EXPECT_EQ(out.rfind("trajectory pairs=", 0), 0u) << out;
  EXPECT_NE(out.find("\nodometry pairs="), std::string::npos) << out;
  EXPECT_NE(out.find("improvement="), std::string::npos) << out;
  EXPECT_EQ(run({"eval-gps", dir_.string()}, nullptr, &err), kExitUsage);
  EXPECT_EQ(run({"eval-gps", dir_.string(), victoria_park(), "--antenna", "3.78"}, nullptr, &err),
            kExitUsage);
  EXPECT_NE(err.find("--antenna"), std::string::npos) << err;
  EXPECT_EQ(run({"eval-gps", (dir_ / "missing").string(), victoria_park()}, nullptr, &err),
            kExitIo);
  // A GPS file none of whose fixes fall within the run's time span.
  const fs::path gps = dir_ / "GPS.txt";
  std::ofstream(gps) << "5000.0 1.0 2.0\n5001.0 1.5 2.5\n";
  EXPECT_EQ(run({"eval-gps", dir_.string(), gps.string()}, nullptr, &err), kExitBadInput);
  EXPECT_NE(err.find("fewer than 2 GPS fixes"), std::string::npos) << err;
}

// Needs no real log: the bundled demo is enough to reach the option check.
TEST(EvalGpsCli, LandmarksOptionIsChecked) {
  std::string err;
  const std::string demo = test::source_dir() + "/resources/demo.log.gz";
  EXPECT_EQ(run({"run", demo, "--landmarks", "lamps", "--out", "/tmp/x"}, nullptr, &err),
            kExitUsage);
  EXPECT_NE(err.find("expected vehicles or trees"), std::string::npos) << err;
}

}  // namespace
}  // namespace parkmap::cli
