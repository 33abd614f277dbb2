// parkmap detect / eval-detect on a simulated log with known truth.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/detection/detection_eval.h"
#include "core/io/log_open.h"
#include "core/io/scan_points_export.h"
#include "core/sim/truth.h"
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

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  for (std::string x; std::getline(ss, x, sep);) f.push_back(x);
  return f;
}

// One street log (seed 4, 400 scans) shared by the tests of this file, and per scan the truth
// vehicles in the sensor frame with whether the scan sees them.
class DetectCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per process: ctest runs each test of this suite as its own process, in
    // parallel, and each sets up (and removes) the suite's folder.
    dir_ = test::binary_dir() + "/detect_cli_test-" + std::to_string(::getpid());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ASSERT_EQ(run({"simulate", "--preset", "street", "--seed", "4", "--scans", "400", "--out",
                   log(), "--truth", truth()}),
              kExitOk);
    const Truth t = load_truth_file(truth());
    auto source = open_log(log());
    while (auto r = source->next()) {
      const auto v = vehicles_in_sensor_frame(t.vehicles, *pose_at(t.trajectory, r->scan.t_s),
                                              r->scan.sensor_in_robot);
      vehicles_.push_back(v);
      seen_.push_back(seen_vehicles(r->scan, v, DetectionMatchOptions{}));
    }
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string log() { return dir_ + "/street.log.gz"; }
  static std::string truth() { return dir_ + "/street.truth.json"; }
  static std::string path(const std::string& name) { return dir_ + "/" + name; }
  // The first scan at or after `from` that sees some vehicle, and that vehicle.
  static std::pair<int, OrientedBox> seen_scan(size_t from) {
    for (size_t k = from; k < seen_.size(); ++k) {
      for (size_t v = 0; v < seen_[k].size(); ++v) {
        if (seen_[k][v]) return {static_cast<int>(k), vehicles_[k][v]};
      }
    }
    return {-1, {}};
  }

  static bool matches(const Pose2& p, const OrientedBox& v) {
    return (p.translation() - v.pose.translation()).norm() <= 0.4 &&
           std::abs(axis_diff(p.theta, v.pose.theta)) <= deg2rad(8.0);
  }

  static std::string dir_;
  static std::vector<std::vector<OrientedBox>> vehicles_;
  static std::vector<std::vector<bool>> seen_;
};
std::string DetectCli::dir_;
std::vector<std::vector<OrientedBox>> DetectCli::vehicles_;
std::vector<std::vector<bool>> DetectCli::seen_;

TEST_F(DetectCli, OneScanJsonHasTheSeenTruthVehicleAccepted) {
  const auto [k, car] = seen_scan(0);
  ASSERT_GE(k, 0) << "the street log sees no vehicle";
  std::string out;
  ASSERT_EQ(run({"detect", log(), "--scan", std::to_string(k), "--json"}, &out), kExitOk);
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["scan"], k);
  EXPECT_EQ(j["beams"], 181);
  ASSERT_FALSE(j["segments"].empty());
  int found = 0, accepted = 0;
  for (const auto& h : j["hypotheses"]) {
    accepted += h["accepted"].get<bool>() ? 1 : 0;
    const Pose2 p(h["x_m"], h["y_m"], h["theta_rad"]);
    if (h["accepted"].get<bool>() && matches(p, car)) {
      ++found;
      EXPECT_EQ(h["reason"], "accepted");
      EXPECT_GT(h["support"].get<double>(), 0.1);
    }
    if (!h["accepted"].get<bool>()) {
      EXPECT_NE(h["reason"], "accepted");
    }
  }
  EXPECT_EQ(found, 1) << out;
  EXPECT_EQ(j["accepted"], accepted);
}

TEST_F(DetectCli, OneScanTableListsEveryHypothesisWithItsReason) {
  const auto [k, car] = seen_scan(0);
  ASSERT_GE(k, 0);
  std::string table, json;
  ASSERT_EQ(run({"detect", log(), "--scan", std::to_string(k)}, &table), kExitOk);
  ASSERT_EQ(run({"detect", log(), "--scan", std::to_string(k), "--json"}, &json), kExitOk);
  const auto j = nlohmann::json::parse(json);
  std::istringstream in(table);
  std::string line;
  std::getline(in, line);
  EXPECT_NE(line.find("scan " + std::to_string(k)), std::string::npos) << line;
  EXPECT_NE(line.find(std::to_string(j["hypotheses"].size()) + " hypotheses"), std::string::npos);
  std::getline(in, line);  // frame note
  std::getline(in, line);  // column header
  EXPECT_NE(line.find("support"), std::string::npos);
  bool car_row = false;
  size_t rows = 0;
  for (; std::getline(in, line); ++rows) {
    std::istringstream row(line);
    int index;
    double x, y, theta_deg, len, score, support;
    std::string accepted;
    row >> index >> x >> y >> theta_deg >> len >> score >> support >> accepted;
    ASSERT_TRUE(row) << line;
    EXPECT_EQ(index, static_cast<int>(rows));
    const auto& h = j["hypotheses"][rows];
    EXPECT_NEAR(x, h["x_m"].get<double>(), 0.006);
    EXPECT_EQ(accepted == "yes", h["accepted"].get<bool>());
    EXPECT_NE(line.find(h["reason"].get<std::string>()), std::string::npos) << line;
    car_row = car_row || (accepted == "yes" && matches(Pose2(x, y, deg2rad(theta_deg)), car));
  }
  EXPECT_EQ(rows, j["hypotheses"].size());
  EXPECT_TRUE(car_row) << table;
}

TEST_F(DetectCli, CsvOfTheWholeLogHasTheSeenVehiclesAndMatchesEvalDetect) {
  ASSERT_EQ(run({"detect", log(), "--out", path("csv"), "--every", "20"}), kExitOk);
  std::ifstream in(path("csv/detections.csv"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "scan,t_s,stage,x_m,y_m,theta_rad,score,support,accepted,reason");
  std::map<int, std::vector<Pose2>> accepted;  // per scan
  long rows = 0, stage2 = 0;
  std::set<int> scans;
  while (std::getline(in, line)) {
    const auto f = split(line, ',');
    ASSERT_EQ(f.size(), 10u) << line;
    const int k = std::stoi(f[0]);
    EXPECT_EQ(k % 20, 0);
    scans.insert(k);
    ++rows;
    const bool acc = f[8] == "1";
    EXPECT_EQ(f[2], acc ? "2" : "1");
    EXPECT_EQ(f[9] == "accepted", acc) << line;
    if (acc) {
      ++stage2;
      accepted[k].push_back(Pose2(std::stod(f[3]), std::stod(f[4]), std::stod(f[5])));
    }
  }
  EXPECT_GT(scans.size(), 10u);
  // Most seen vehicles of the evaluated scans have an accepted row at their pose.
  int seen = 0, found = 0;
  for (size_t k = 0; k < seen_.size(); k += 20) {
    for (size_t v = 0; v < seen_[k].size(); ++v) {
      if (!seen_[k][v]) continue;
      ++seen;
      bool hit = false;
      for (const Pose2& p : accepted[static_cast<int>(k)]) hit = hit || matches(p, vehicles_[k][v]);
      found += hit ? 1 : 0;
    }
  }
  ASSERT_GT(seen, 5);
  EXPECT_GE(found, 0.85 * seen) << found << " of " << seen;

  // eval-detect over the same scans counts the same hypotheses.
  std::string out;
  ASSERT_EQ(run({"eval-detect", log(), truth(), "--every", "20", "--json"}, &out), kExitOk);
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["scans"], 20);
  EXPECT_EQ(j["stage1"]["hypotheses"], rows);
  EXPECT_EQ(j["stage2"]["hypotheses"], stage2);
  EXPECT_EQ(j["stage2"]["seen"], seen);
  EXPECT_EQ(j["stage2"]["seen_matched"], found);
  EXPECT_GE(j["stage2"]["precision"].get<double>(), 0.9);
  EXPECT_LT(j["stage1"]["precision"].get<double>(), 0.5);  // the figs. 6-7 effect

  // The observation noise covers every stage-2 match once for the axis, once across and once
  // along; on the simulator the errors are of the order the model assumes (within x3 of it).
  const auto& noise = j["observation_noise"];
  const long matched = j["stage2"]["matched"].get<long>();
  EXPECT_EQ(noise["axis_long_side"]["n"].get<long>() + noise["axis_end_only"]["n"].get<long>(),
            matched);
  EXPECT_EQ(noise["across"]["n"].get<long>(), matched);
  EXPECT_EQ(noise["along_length_measured"]["n"].get<long>() +
                noise["along_model_length"]["n"].get<long>() +
                noise["along_no_short_side"]["n"].get<long>(),
            matched);
  EXPECT_EQ(noise["axis_end_only"]["parameter"], "slam.obs_sigma_theta_end_only_rad");
  for (const char* k : {"axis_long_side", "across", "along_model_length"}) {
    const double rms = noise[k]["rms"].get<double>(), model = noise[k]["model_std"].get<double>();
    EXPECT_GT(noise[k]["n"].get<long>(), 0) << k;
    EXPECT_GT(rms, model / 3) << k;
    EXPECT_LT(rms, model * 3) << k;
  }
}

TEST_F(DetectCli, EvalDetectContextScoresTheDetectionsAfterTheChecksOnRecentScans) {
  // --context runs the structure checks on recent scans (placed by the log's odometry) as
  // `parkmap run` does; without it, those options change nothing.
  std::ofstream(path("strict.json"))
      << R"({"structure": {"max_points_inside": 0, "inside_margin_length_m": 0.0,
                           "inside_margin_width_m": 0.0}})";
  auto eval = [&](std::vector<std::string> extra) {
    Argv argv = {"eval-detect", log(), truth(), "--every", "2", "--json"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    std::string out;
    EXPECT_EQ(run(argv, &out), kExitOk);
    return nlohmann::json::parse(out);
  };
  const auto bare = eval({});
  const auto bare_strict = eval({"--params", path("strict.json")});
  const auto context = eval({"--context"});
  const auto strict = eval({"--context", "--params", path("strict.json")});
  EXPECT_FALSE(bare["context"].get<bool>());
  EXPECT_TRUE(context["context"].get<bool>());
  EXPECT_EQ(bare_strict["stage2"], bare["stage2"]);
  for (const auto* j : {&context, &strict}) EXPECT_EQ((*j)["stage1"], bare["stage1"]);
  const long n = bare["stage2"]["hypotheses"].get<long>();
  EXPECT_LE(context["stage2"]["hypotheses"].get<long>(), n);
  // Any point of a recent scan inside a box rejects it: the cars' own far sides, seen before
  // from the other side, are now inside theirs.
  EXPECT_LT(strict["stage2"]["hypotheses"].get<long>(),
            context["stage2"]["hypotheses"].get<long>());
}

TEST_F(DetectCli, EvalDetectNoiseModelFollowsTheParams) {
  std::string out, doubled;
  ASSERT_EQ(run({"eval-detect", log(), truth(), "--every", "50"}, &out), kExitOk);
  std::ofstream(path("wide.json")) << R"({"slam": {"obs_sigma_theta_rad": 0.024}})";
  ASSERT_EQ(run({"eval-detect", log(), truth(), "--every", "50", "--params", path("wide.json")},
                &doubled),
            kExitOk);
  auto line = [](const std::string& text, const std::string& key) {
    const size_t at = text.find("\nnoise " + key + " ");
    return at == std::string::npos ? std::string()
                                   : text.substr(at + 1, text.find('\n', at + 1) - at - 1);
  };
  const std::string a = line(out, "axis_long_side"), b = line(doubled, "axis_long_side");
  ASSERT_FALSE(a.empty()) << out;
  // The same errors, the model std as configured: 0.012 rad = 0.688 deg, 0.024 rad = 1.375 deg.
  EXPECT_NE(a.find("model=0.688 deg (slam.obs_sigma_theta_rad)"), std::string::npos) << a;
  EXPECT_NE(b.find("model=1.375 deg"), std::string::npos) << b;
  EXPECT_EQ(a.substr(0, a.find(" model=")), b.substr(0, b.find(" model=")));
  for (const char* k : {"axis_end_only", "across", "along_length_measured", "along_model_length",
                        "along_no_short_side"}) {
    EXPECT_FALSE(line(out, k).empty()) << k << "\n" << out;
  }
}

TEST_F(DetectCli, EvalDetectTextHasOneLinePerStage) {
  std::string out;
  ASSERT_EQ(run({"eval-detect", log(), truth(), "--every", "50"}, &out), kExitOk);
  EXPECT_NE(out.find("8 scans of 400 (every 50)"), std::string::npos) << out;
  for (const char* stage : {"\nstage1 precision=", "\nstage2 precision="}) {
    const size_t at = out.find(stage);
    ASSERT_NE(at, std::string::npos) << out;
    const std::string line = out.substr(at + 1, out.find('\n', at + 1) - at - 1);
    for (const char* key : {" recall=", " centre_err_m=", " axis_err_deg=", " seen="}) {
      EXPECT_NE(line.find(key), std::string::npos) << line;
    }
  }
}

TEST_F(DetectCli, EvalDetectErrorsListsMissesWithTheNearestHypothesis) {
  std::string out, all;
  ASSERT_EQ(run({"eval-detect", log(), truth(), "--every", "10", "--json"}, &all), kExitOk);
  ASSERT_EQ(run({"eval-detect", log(), truth(), "--every", "10", "--errors"}, &out), kExitOk);
  const auto j = nlohmann::json::parse(all);
  const long missed = j["stage2"]["seen"].get<long>() - j["stage2"]["seen_matched"].get<long>();
  const long false_accepted =
      j["stage2"]["hypotheses"].get<long>() - j["stage2"]["matched"].get<long>();
  long missed_lines = 0, false_lines = 0;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    missed_lines += line.find(": missed vehicle ") != std::string::npos ? 1 : 0;
    false_lines += line.find(": false vehicle ") != std::string::npos ? 1 : 0;
  }
  EXPECT_EQ(missed_lines, missed);
  // Accepted hypotheses matching unseen vehicles are not errors, so at most this many.
  EXPECT_LE(false_lines, false_accepted);
}

TEST_F(DetectCli, UsageAndInputErrors) {
  std::string err;
  EXPECT_EQ(run({"detect", log()}, nullptr, &err), kExitUsage);
  EXPECT_NE(err.find("--scan K"), std::string::npos) << err;
  EXPECT_EQ(run({"detect", log(), "--scan", "1", "--out", path("x")}), kExitUsage);
  EXPECT_EQ(run({"detect", log(), "--scan", "-1"}), kExitUsage);
  EXPECT_EQ(run({"detect", log(), "--out", path("x"), "--json"}), kExitUsage);
  EXPECT_EQ(run({"detect", log(), "--scan", "400"}, nullptr, &err), kExitBadInput);
  EXPECT_NE(err.find("no scan 400"), std::string::npos) << err;
  EXPECT_EQ(run({"detect", path("missing.log"), "--scan", "0"}, nullptr, &err), kExitIo);
  EXPECT_NE(err.find("missing.log"), std::string::npos) << err;
  EXPECT_EQ(run({"eval-detect", log()}), kExitUsage);
  EXPECT_EQ(run({"eval-detect", log(), truth(), "--every", "0"}), kExitUsage);
  std::ofstream(path("no_traj.json")) << R"({"format": "parkmap.truth/1", "vehicles": []})";
  EXPECT_EQ(run({"eval-detect", log(), path("no_traj.json")}, nullptr, &err), kExitBadInput);
  EXPECT_NE(err.find("no_traj.json"), std::string::npos) << err;
  std::string out;
  EXPECT_EQ(run({"detect", "--help"}, &out), kExitOk);
  EXPECT_NE(out.find("--out DIR"), std::string::npos);
  EXPECT_EQ(run({"eval-detect", "--help"}, &out), kExitOk);
  EXPECT_NE(out.find("--every N"), std::string::npos);
}

}  // namespace
}  // namespace parkmap::cli
