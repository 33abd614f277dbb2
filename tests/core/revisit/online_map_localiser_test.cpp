// A second visit tracked live in the first visit's map (issue 20 item 4): two simulated visits
// of the garage on the same path and schedule, the second a revisit (churn 0.3) whose odometry
// has a heading bias. Known answers: the truth of the second visit at every step; the tracker
// fed step by step ends where localise_steps ends on the same steps and poses.
#include "core/revisit/online_map_localiser.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/io/log_open.h"
#include "core/pipeline/pipeline.h"
#include "core/revisit/map_localisation.h"
#include "core/revisit/structure_points.h"
#include "core/sim/presets.h"
#include "core/sim/revisit.h"
#include "core/sim/simulated_log.h"
#include "core/sim/simulator.h"
#include "tests/test_paths.h"

namespace parkmap {
namespace {

namespace fs = std::filesystem;

class OnlineMapLocaliserTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::binary_dir() + "/online_map_localiser_test-" + std::to_string(::getpid());
    fs::create_directories(dir_);
    SimOptions o;
    o.scans = 1000;
    const Layout layout = preset_layout("garage");
    const std::string truth1 = dir_ + "/v1.truth.json";
    write_simulated_log(layout, o, 1, dir_ + "/v1.log", truth1);
    const RevisitScene revisit = make_revisit(layout, Simulator::world_in_layout(layout, o),
                                              load_truth_file(truth1), {0.3, 1}, truth1);
    // The revisit's odometry turns 0.02 rad too much per metre driven (default 0.0003).
    SimOptions drifting = o;
    drifting.odom_yaw_bias_rad_per_m = 0.02;
    write_simulated_log(layout, drifting, 2, dir_ + "/v2.log", dir_ + "/v2.truth.json", "",
                        &revisit);
    truth2_ = new Truth(load_truth_file(dir_ + "/v2.truth.json"));
    Pipeline first{Params{}};
    auto source = open_log(dir_ + "/v1.log");
    while (auto r = source->next()) first.step(r->scan, r->odometry);
    const VehicleMap map = first.build_map();
    path1_ = new Trajectory(map.trajectory);
    saved_ = saved_map_structure(structure_points(first.refinement_steps(), map.trajectory),
                                 Pose2(), Params{}.scanmatch);
  }
  static void TearDownTestSuite() {
    delete truth2_;
    delete path1_;
    saved_.reset();
    fs::remove_all(dir_);
  }
  static inline std::string dir_;
  static inline Truth* truth2_ = nullptr;
  static inline Trajectory* path1_ = nullptr;  // visit 1's refined path: the saved frame
  static inline std::shared_ptr<const SavedMapStructure> saved_;
};

double distance(const Pose2& a, const Pose2& b) {
  return (a.translation() - b.translation()).norm();
}

TEST_F(OnlineMapLocaliserTest, TrackingStaysOnTheTruthWhileTheRunDrifts) {
  Pipeline p{Params{}};
  p.localise_in(saved_, true);
  auto source = open_log(dir_ + "/v2.log");
  double worst_tracked = 0.0, last_run = 0.0, worst_transform = 0.0, sum2 = 0.0;
  double worst_saved = 0.0, sum2_saved = 0.0;
  int n = 0;
  std::optional<MapTracking> last;
  while (auto r = source->next()) {
    const auto f = p.step(r->scan, r->odometry);
    if (!f->updated || !f->saved_tracking) continue;
    const MapTracking& t = *f->saved_tracking;
    const Pose2& truth = truth2_->trajectory[static_cast<size_t>(f->index)].pose;
    // Both visits drive one path on one schedule: scan k of each is at one place.
    const double s = distance(t.estimate.delta, (*path1_)[static_cast<size_t>(f->index)].pose);
    worst_saved = std::max(worst_saved, s);
    sum2_saved += s * s;
    const double e = distance(t.estimate.delta, truth);
    worst_tracked = std::max(worst_tracked, e);
    sum2 += e * e;
    ++n;
    // The transform moves the run's own pose onto the truth as well (it is made from it).
    worst_transform = std::max(worst_transform, distance(t.run_to_saved * f->mean_pose, truth));
    last_run = distance(f->mean_pose, truth);
    last = t;
  }
  ASSERT_TRUE(last.has_value());
  EXPECT_GT(last->steps, 40);
  EXPECT_GT(last->used, 0.8 * last->steps) << last->used << " of " << last->steps;
  // Against the saved frame (visit 1's estimate of the same places) ...
  const double rms_saved = std::sqrt(sum2_saved / n);
  EXPECT_LT(rms_saved, 0.05);
  EXPECT_LT(worst_saved, 0.1);
  // ... and the truth, which adds visit 1's own error (~0.08 m).
  const double rms = std::sqrt(sum2 / n);
  EXPECT_LT(rms, 0.1);
  EXPECT_LT(worst_tracked, 0.25);
  EXPECT_LT(worst_transform, 0.25);
  // The run in its own frame drifted away (the heading bias), and the transform says so.
  EXPECT_GT(last_run, 0.5) << "tracked " << worst_tracked;
  EXPECT_GT(std::hypot(last->run_to_saved.x, last->run_to_saved.y) +
                std::abs(last->run_to_saved.theta) * 10.0,
            0.5);
  std::printf(
      "saved frame rms %.3f worst %.3f m; truth rms %.3f worst %.3f m; run at the end %.3f m; "
      "used %d of %d; %.2f ms a step\n",
      rms_saved, worst_saved, rms, worst_tracked, last_run, last->used, last->steps, last->step_ms);
}

TEST_F(OnlineMapLocaliserTest, EndsWhereLocaliseStepsEnds) {
  Pipeline p{Params{}};
  p.localise_in(saved_, true);
  auto source = open_log(dir_ + "/v2.log");
  std::shared_ptr<const Frame> f;
  while (auto r = source->next()) f = p.step(r->scan, r->odometry);
  ASSERT_TRUE(f && f->saved_tracking);
  const MapTracking& t = *f->saved_tracking;
  // The same steps along the same dead reckoning (the scan link, else the odometry, else the
  // mean pose's motion: Pipeline::record_step's rule, composed in the same order) from the
  // first step's mean pose, as one batch.
  const RefinementSteps& steps = p.refinement_steps();
  const Trajectory mean = p.mean_trajectory().to_trajectory();
  std::vector<Pose2> path;
  for (size_t i = 0; i < steps.size(); ++i) {
    const RefinementStep& s = *steps[i];
    const Pose2 at = mean[static_cast<size_t>(s.scan)].pose;
    if (i == 0) {
      path.push_back(at);
    } else if (s.scan_link) {
      path.push_back(path.back() * s.scan_link->delta);
    } else if (s.linked && steps[i - 1]->odometry && s.odometry) {
      path.push_back(path.back() * steps[i - 1]->odometry->between(*s.odometry));
    } else {
      path.push_back(path.back() * mean[static_cast<size_t>(steps[i - 1]->scan)].pose.between(at));
    }
  }
  const Params params;
  const MapLocalisation batch =
      localise_steps(steps, path, *saved_, params.scanmatch, params.slam, params.revisit);
  EXPECT_EQ(batch.steps, t.steps);
  EXPECT_EQ(static_cast<int>(batch.priors.size()), t.used);
  EXPECT_EQ(batch.gated, t.gated);
  EXPECT_EQ(batch.mean_score, t.mean_score);
  ASSERT_FALSE(batch.priors.empty());
  ASSERT_EQ(t.steps_since_fix, 0);  // the last step was used: its prior is the last of both
  EXPECT_EQ(batch.priors.back().step, static_cast<int>(steps.size()) - 1);
  // The filter's estimate after fusing that prior lies within the match's spread of it.
  EXPECT_LT(distance(batch.priors.back().pose, t.estimate.delta), 0.02);
}

// Without points a step is only predicted: the counts stay, the pose follows the run's motion.
TEST_F(OnlineMapLocaliserTest, AStepWithoutPointsIsPredictedOnly) {
  const Params params;
  OnlineMapLocaliser tracker(Pose2(1.0, 2.0, 0.5), params.scanmatch, params.slam, params.revisit);
  tracker.step(Pose2(), Pose2(), nullptr, *saved_);
  tracker.step(Pose2(1.0, 0.0, 0.0), Pose2(1.0, 0.0, 0.0), nullptr, *saved_);
  const MapTracking& t = tracker.tracking();
  EXPECT_EQ(t.steps, 0);
  EXPECT_EQ(t.used, 0);
  EXPECT_NEAR(t.estimate.delta.x, 1.0 + std::cos(0.5), 1e-12);
  EXPECT_NEAR(t.estimate.delta.y, 2.0 + std::sin(0.5), 1e-12);
  EXPECT_NEAR(t.run_to_saved.x, 1.0, 1e-12);
  EXPECT_NEAR(t.run_to_saved.theta, 0.5, 1e-12);
  EXPECT_GT(t.estimate.cov(0, 0), params.revisit.initial_sigma_m * params.revisit.initial_sigma_m);
}

}  // namespace
}  // namespace parkmap
