// `parkmap inspect` on a short simulated surface lot that `parkmap run` mapped: the contact
// sheet is a grid of tiles sized for map.json's vehicle count; a map without vehicles gives the
// "no vehicles" sheet; missing inputs, a trajectory shorter than the log and bad options are
// reported naming the file, with the exit codes of DESIGN.md.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/io/map_json.h"
#include "tests/app/cli/cli_test_helpers.h"
#include "tests/test_paths.h"

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;

class InspectCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per process: ctest runs each test in its own process, in parallel.
    dir_ = fs::path(test::binary_dir()) / ("inspect_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    CliResult r =
        run_captured({"simulate", "--preset", "surface-lot", "--seed", "1", "--scans", "300",
                      "--out", log(), "--truth", (dir_ / "lot.truth.json").string()});
    ASSERT_EQ(r.rc, kExitOk) << r.err;
    r = run_captured(
        {"run", log(), "--particles", "20", "--seed", "1", "--out", outdir().string()});
    ASSERT_EQ(r.rc, kExitOk) << r.err;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string log() { return (dir_ / "lot.log.gz").string(); }
  static fs::path outdir() { return dir_ / "run"; }
  // A copy of the run folder that a test may change.
  static fs::path copy_of_run(const std::string& name) {
    const fs::path copy = dir_ / name;
    fs::remove_all(copy);
    fs::copy(outdir(), copy, fs::copy_options::recursive);
    return copy;
  }
  static fs::path dir_;
};
fs::path InspectCli::dir_;

TEST_F(InspectCli, WritesASheetSizedForTheMapsVehicles) {
  const fs::path sheet = dir_ / "sheets" / "lot.png";  // the folder is created
  const CliResult r = run_captured({"inspect", outdir().string(), "--log", log(), "--contact-sheet",
                                    sheet.string(), "--tile-px", "100", "--scale-bar"});
  ASSERT_EQ(r.rc, kExitOk) << r.err;
  EXPECT_NE(r.out.find("wrote " + sheet.string()), std::string::npos) << r.out;
  const size_t n = load_map_file((outdir() / "map.json").string()).vehicles.size();
  ASSERT_GT(n, 1u);
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const int rows = static_cast<int>((n + columns - 1) / columns);
  const cv::Mat png = cv::imread(sheet.string());
  ASSERT_FALSE(png.empty());
  EXPECT_EQ(png.cols, columns * 100);
  EXPECT_EQ(png.rows, 32 + rows * 100);
  // No temporary file is left beside it (written atomically).
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(sheet.parent_path())) ++files;
  EXPECT_EQ(files, 1);
  EXPECT_TRUE(r.err.find('\r') == std::string::npos)
      << "no progress bar when stderr is no terminal";
}

TEST_F(InspectCli, ColumnsAndClassesFromMapJson) {
  // A map.json with the optional "class" field (and extra measured fields) is read.
  const fs::path copy = copy_of_run("classes");
  nlohmann::json j;
  std::ifstream(copy / "map.json") >> j;
  for (auto& v : j["vehicles"]) {
    v["class"] = "car";
    v["length_std_m"] = 0.1;
  }
  std::ofstream(copy / "map.json") << j.dump();
  const fs::path sheet = dir_ / "classes.png";
  const CliResult r =
      run_captured({"inspect", copy.string(), "--log", log(), "--contact-sheet", sheet.string(),
                    "--tile-px", "80", "--columns", "1", "--radius-m", "4", "--no-scale-bar"});
  ASSERT_EQ(r.rc, kExitOk) << r.err;
  const cv::Mat png = cv::imread(sheet.string());
  EXPECT_EQ(png.cols, 80);
  EXPECT_EQ(png.rows, 32 + 80 * static_cast<int>(j["vehicles"].size()));
}

TEST_F(InspectCli, AMapWithoutVehiclesGivesTheEmptySheet) {
  const fs::path copy = copy_of_run("empty");
  VehicleMap map = load_map_file((copy / "map.json").string());
  map.vehicles.clear();
  save_map_file((copy / "map.json").string(), map);
  const fs::path sheet = dir_ / "empty.png";
  const CliResult r =
      run_captured({"inspect", copy.string(), "--log", log(), "--contact-sheet", sheet.string()});
  ASSERT_EQ(r.rc, kExitOk) << r.err;
  const cv::Mat png = cv::imread(sheet.string());
  EXPECT_EQ(png.cols, 200);
  EXPECT_EQ(png.rows, 32 + 200);
}

TEST_F(InspectCli, MissingOutdirOrMapJsonIsNamed) {
  const std::string sheet = (dir_ / "never.png").string();
  const fs::path absent = dir_ / "absent";
  CliResult r =
      run_captured({"inspect", absent.string(), "--log", log(), "--contact-sheet", sheet});
  EXPECT_EQ(r.rc, kExitIo);
  EXPECT_NE(r.err.find(absent.string() + ": no such folder"), std::string::npos) << r.err;
  const fs::path copy = copy_of_run("no-map");
  fs::remove(copy / "map.json");
  r = run_captured({"inspect", copy.string(), "--log", log(), "--contact-sheet", sheet});
  EXPECT_EQ(r.rc, kExitIo);
  EXPECT_NE(r.err.find((copy / "map.json").string() + ": no such file"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("parkmap run"), std::string::npos) << r.err;
  fs::remove(copy / "trajectory.csv");
  save_map_file((copy / "map.json").string(), VehicleMap{});
  r = run_captured({"inspect", copy.string(), "--log", log(), "--contact-sheet", sheet});
  EXPECT_EQ(r.rc, kExitIo);
  EXPECT_NE(r.err.find((copy / "trajectory.csv").string()), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(sheet));
}

TEST_F(InspectCli, ANonexistentLogIsNamed) {
  const std::string missing = (dir_ / "missing.log").string();
  const CliResult r = run_captured({"inspect", outdir().string(), "--log", missing,
                                    "--contact-sheet", (dir_ / "never.png").string()});
  EXPECT_EQ(r.rc, kExitIo);
  EXPECT_NE(r.err.find(missing), std::string::npos) << r.err;
}

TEST_F(InspectCli, ATrajectoryShorterThanTheLogIsBadInput) {
  // Keep the header and the first 100 poses of 300.
  const fs::path copy = copy_of_run("short");
  std::ifstream in(outdir() / "trajectory.csv");
  std::ofstream cut(copy / "trajectory.csv");
  std::string line;
  for (int i = 0; i <= 100 && std::getline(in, line); ++i) cut << line << "\n";
  cut.close();
  const CliResult r = run_captured(
      {"inspect", copy.string(), "--log", log(), "--contact-sheet", (dir_ / "never.png").string()});
  EXPECT_EQ(r.rc, kExitBadInput);
  EXPECT_NE(r.err.find(log() + ": "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("of 300 scans lie outside the time span"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find((copy / "trajectory.csv").string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the first is scan 1"), std::string::npos) << r.err;  // 1xx
  EXPECT_FALSE(fs::exists(dir_ / "never.png"));
}

TEST_F(InspectCli, UsageErrors) {
  const std::string o = outdir().string(), l = log(), s = (dir_ / "never.png").string();
  for (const Argv& argv :
       {Argv{"inspect", o, "--log", l}, Argv{"inspect", o, "--contact-sheet", s},
        Argv{"inspect", "--log", l, "--contact-sheet", s},
        Argv{"inspect", o, "--log", l, "--contact-sheet", s, "--tile-px", "10"},
        Argv{"inspect", o, "--log", l, "--contact-sheet", s, "--columns", "-2"},
        Argv{"inspect", o, "--log", l, "--contact-sheet", s, "--radius-m", "0"},
        Argv{"inspect", o, "--log", l, "--contact-sheet", s, "--scale-bar", "--no-scale-bar"}}) {
    const CliResult r = run_captured(argv);
    EXPECT_EQ(r.rc, kExitUsage) << argv.back() << ": " << r.err;
    EXPECT_NE(r.err.find("Usage: parkmap inspect"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(s));
  const CliResult help = run_captured({"--help"});
  EXPECT_NE(help.out.find("inspect OUTDIR --log LOG --contact-sheet SHEET.png"), std::string::npos);
}

}  // namespace
}  // namespace parkmap::cli
