// parkmap tune on short simulated logs: it recovers from a bad start, writes what it says, and
// refuses bad arguments.
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <sstream>
#include <thread>

#include "app/cli/args.h"
#include "core/io/params_json.h"
#include "tests/app/cli/cli_test_helpers.h"
#include "tests/test_paths.h"

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;

class TuneCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::binary_dir() + "/tune_cli_test-" + std::to_string(::getpid());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const char* seed : {"1", "2"}) {
      const std::string s = seed;
      ASSERT_EQ(
          run_captured({"simulate", "--preset", "garage", "--seed", s, "--scans", "200", "--out",
                        dir_ + "/g" + s + ".log", "--truth", dir_ + "/g" + s + ".truth.json"})
              .rc,
          kExitOk);
    }
    // A start a user could have: the support threshold of eq. 1 far too high, so stage 2
    // rejects most cars.
    Params bad;
    bad.gating.support_threshold = 0.28;
    save_params_file(dir_ + "/bad.json", bad);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string p(const std::string& name) { return dir_ + "/" + name; }
  static inline std::string dir_;
};

// The value after `key=` on the line starting with `prefix`.
double field(const std::string& text, const std::string& prefix, const std::string& key) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(prefix, 0) != 0) continue;
    const auto at = line.find(" " + key + "=");
    if (at == std::string::npos) break;
    return std::stod(line.substr(at + key.size() + 2));
  }
  ADD_FAILURE() << "no " << key << " on a line '" << prefix << "' in:\n" << text;
  return 0.0;
}

TEST_F(TuneCli, RecoversFromABadStartAndWritesItsFiles) {
  const CliResult r =
      run_captured({"tune", p("g1.log"), "--truth", p("g1.truth.json"), "--validate",
                    p("g2.log") + ":" + p("g2.truth.json"), "--params", p("bad.json"), "--budget",
                    "30", "--jobs", "2", "--params-out", p("out/best.json")});
  ASSERT_EQ(r.rc, kExitOk) << r.err;
  const double start = field(r.out, "start ", "f1"), best = field(r.out, "best  ", "f1");
  const double v0 = field(r.out, "validation start ", "f1");
  const double v1 = field(r.out, "validation best  ", "f1");
  EXPECT_GT(best, start + 0.05) << r.out;
  EXPECT_GT(v1, v0 + 0.05) << r.out;  // it generalises to another seed of the car park
  EXPECT_NE(r.out.find("moved gating.support_threshold 0.2800 -> "), std::string::npos) << r.out;

  // BEST.json is a valid params file (what `params --check` checks) holding the best trial.
  const Params tuned = load_params_file(p("out/best.json"));
  EXPECT_LT(tuned.gating.support_threshold, 0.28);
  EXPECT_EQ(run_captured({"params", "--check", p("out/best.json")}).rc, kExitOk);
  // trials.csv: a header and one row per trial; tune.png beside it (BEST.json's folder).
  std::istringstream csv(file_bytes(p("out/trials.csv")));
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("trial,generation,objective,f1,precision,recall,trajectory_rmse_m,"
                         "histogram.peak_threshold,",
                         0),
            0u)
      << header;
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 30);
  EXPECT_EQ(file_bytes(p("out/tune.png")).substr(1, 3), "PNG");
}

// The same search on 1 and 2 threads: the same trials.
TEST_F(TuneCli, TheSearchDoesNotDependOnTheThreads) {
  for (const char* j : {"1", "2"}) {
    ASSERT_EQ(run_captured({"tune", p("g1.log"), "--truth", p("g1.truth.json"), "--budget", "8",
                            "--jobs", j, "--params-out", p(std::string("j") + j + "/best.json")})
                  .rc,
              kExitOk);
  }
  EXPECT_EQ(file_bytes(p("j1/trials.csv")), file_bytes(p("j2/trials.csv")));
  EXPECT_FALSE(file_bytes(p("j1/trials.csv")).empty());
}

TEST_F(TuneCli, RefusesBadArguments) {
  const std::string g = p("g1.log"), t = p("g1.truth.json"), out = p("x/best.json");
  auto rc = [](const Argv& a) { return run_captured(a).rc; };
  EXPECT_EQ(rc({"tune", g, "--params-out", out}), kExitUsage);  // no truth
  EXPECT_EQ(rc({"tune", g, p("g2.log"), "--truth", t, "--params-out", out}), kExitUsage);
  EXPECT_EQ(rc({"tune", g, "--truth", t}), kExitUsage);  // no --params-out
  EXPECT_EQ(rc({"tune", g, "--truth", t, "--tune", "gating", "--params-out", out}), kExitUsage);
  EXPECT_EQ(rc({"tune", g, "--truth", t, "--budget", "0", "--params-out", out}), kExitUsage);
  EXPECT_EQ(rc({"tune", g, "--truth", t, "--validate", "nocolon", "--params-out", out}),
            kExitUsage);
  const CliResult missing =
      run_captured({"tune", p("none.log"), "--truth", t, "--params-out", out});
  EXPECT_NE(missing.rc, kExitOk);
  EXPECT_NE(missing.err.find("none.log"), std::string::npos) << missing.err;
  EXPECT_EQ(rc({"tune", g, "--truth", p("g1.log"), "--params-out", out}), kExitBadInput);
  EXPECT_FALSE(fs::exists(out));
}

// --tune slam scores the final map and its path: the trials carry the trajectory's error.
TEST_F(TuneCli, ASlamTuneScoresTheMapAndItsPath) {
  const CliResult r = run_captured({"tune", p("g1.log"), "--truth", p("g1.truth.json"), "--tune",
                                    "slam", "--budget", "6", "--params-out", p("slam/best.json")});
  ASSERT_EQ(r.rc, kExitOk) << r.err;
  EXPECT_NE(r.out.find("10 options (slam)"), std::string::npos) << r.out;
  const double rmse = field(r.out, "start ", "trajectory_rmse_m");
  EXPECT_GT(rmse, 0.0);
  EXPECT_LT(rmse, 0.5);
  // objective = F1 - 0.1 x RMSE (precision above the floor here).
  EXPECT_NEAR(field(r.out, "start ", "objective"), field(r.out, "start ", "f1") - 0.1 * rmse,
              0.002);
  std::istringstream csv(file_bytes(p("slam/trials.csv")));
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find(",slam.obs_sigma_xy_m,"), std::string::npos) << header;
}

// Ctrl-C (SIGINT) ends the search with the trials so far written and the best kept.
TEST_F(TuneCli, SigintKeepsTheBestSoFar) {
  CliResult r{-1, "", ""};
  std::thread tune([&] {
    r = run_captured({"tune", p("g1.log"), "--truth", p("g1.truth.json"), "--params", p("bad.json"),
                      "--budget", "100000", "--params-out", p("int/best.json")});
  });
  std::this_thread::sleep_for(std::chrono::seconds(3));
  kill(getpid(), SIGINT);
  tune.join();
  ASSERT_EQ(r.rc, kExitOk) << r.err;
  EXPECT_NE(r.out.find("stopped after "), std::string::npos) << r.out;
  std::istringstream csv(file_bytes(p("int/trials.csv")));
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_GE(lines, 2);  // the header and at least the start
  EXPECT_LT(lines, 100001);
  EXPECT_NO_THROW(load_params_file(p("int/best.json")));
}

TEST(TuneHelp, StatesTheObjective) {
  const CliResult r = run_captured({"tune", "--help"});
  EXPECT_EQ(r.rc, kExitOk);
  EXPECT_NE(r.out.find("Objective: F1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("precision floor"), std::string::npos);
}

}  // namespace
}  // namespace parkmap::cli
