// `parkmap eval-traj`: a trajectory against a reference CSV after the best rigid fit (a moved
// copy scores zero, a known offset its size), time matching, usage and bad-input exits.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/io/trajectory_csv.h"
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

class EvalTraj : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(test::binary_dir()) / ("eval_traj_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    // A quarter circle of radius 10 m, one pose per 0.1 s.
    for (int i = 0; i <= 100; ++i) {
      const double a = 0.5 * M_PI * i / 100.0;
      reference_.push_back({0.1 * i, Pose2(10.0 * std::sin(a), 10.0 - 10.0 * std::cos(a), a)});
    }
    save_trajectory_csv(path("ref.csv"), reference_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
  Trajectory reference_;
};

TEST_F(EvalTraj, ARigidlyMovedCopyScoresZero) {
  const Pose2 moved(3.0, -2.0, 0.7);
  Trajectory t;
  for (const auto& p : reference_) t.push_back({p.t_s, moved * p.pose});
  save_trajectory_csv(path("t.csv"), t);
  std::string out;
  ASSERT_EQ(run({"eval-traj", path("t.csv"), path("ref.csv")}, &out), kExitOk);
  EXPECT_NE(out.find("ate_m=0.0000 max_m=0.0000 pairs=101"), std::string::npos) << out;
}

TEST_F(EvalTraj, AnAlternatingOffsetIsItsSizeAndPairsAreMatchedByTime) {
  // Every other pose 0.2 m off sideways: no rigid fit removes it; times shifted by 10 ms.
  Trajectory t;
  for (size_t i = 0; i < reference_.size(); ++i) {
    const double d = i % 2 ? 0.1 : -0.1;
    t.push_back({reference_[i].t_s + 0.01, reference_[i].pose * Pose2(0.0, d, 0.0)});
  }
  save_trajectory_csv(path("t.csv"), t);
  std::string out;
  ASSERT_EQ(run({"eval-traj", path("t.csv"), path("ref.csv"), "--json"}, &out), kExitOk);
  const auto j = nlohmann::json::parse(out);
  EXPECT_NEAR(j.at("ate_m").get<double>(), 0.1, 0.005);
  EXPECT_EQ(j.at("pairs"), 101);
  ASSERT_EQ(run({"eval-traj", path("t.csv"), path("ref.csv"), "--max-dt", "0.001"}, &out),
            kExitBadInput);
}

TEST_F(EvalTraj, UsageAndBadInput) {
  std::string err;
  EXPECT_EQ(run({"eval-traj", path("ref.csv")}, nullptr, &err), kExitUsage);
  EXPECT_EQ(run({"eval-traj", "--help"}, nullptr, &err), kExitOk);
  {
    std::ofstream bad(path("bad.csv"));
    bad << "t_s,x_m,y_m,theta_rad\n0,0,0,0\n0.1,zero,0,0\n";
  }
  EXPECT_EQ(run({"eval-traj", path("bad.csv"), path("ref.csv")}, nullptr, &err), kExitBadInput);
  EXPECT_NE(err.find("bad.csv:3"), std::string::npos) << err;
}

}  // namespace
}  // namespace parkmap::cli
