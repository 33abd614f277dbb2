// The scan links' noise measured in the refinement (core/mapping/link_noise_scale.h,
// mapping.refine_link_noise_*) on the synthetic loop of refinement_world.h.
#include <gtest/gtest.h>

#include <random>

#include "core/mapping/map_refinement.h"
#include "tests/core/mapping/refinement_world.h"

namespace parkmap {
namespace {

using namespace parkmap::test;  // NOLINT: the shared synthetic world

// Exact odometry (the loop's truth) and a scan link on every step whose errors are drawn with
// `true_factor` times the std its covariance claims (5 mm, 1 mrad per step).
RefinementSteps with_links(const World& w, double true_factor) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<RefinementStep> steps = w.steps;
  for (size_t i = 1; i < steps.size(); ++i) {
    const Pose2 d = w.truth[i - 1].between(w.truth[i]);
    MotionEstimate link;
    link.delta = Pose2(d.x + 0.005 * true_factor * n01(rng), d.y + 0.005 * true_factor * n01(rng),
                       d.theta + 0.001 * true_factor * n01(rng));
    link.cov = Eigen::Vector3d(0.005 * 0.005, 0.005 * 0.005, 0.001 * 0.001).asDiagonal();
    steps[i].scan_link = link;
  }
  return shared(steps);
}

TEST(MapRefinement, ScanLinksNoisierThanTheySayAreWidenedAndBendAnExactOdometryLess) {
  const World w = make_world(0.0);
  MappingOptions on;  // the links' noise measured (the default)
  MappingOptions off = on;
  off.refine_link_noise_max_scale = 1.0;
  // Honest links: left as they are.
  EXPECT_EQ(refine_map(with_links(w, 1.0), w.truth, {}, slam_options(), on).link_noise_scale, 1.0);
  // Links 8x noisier in std than their covariance (the real logs are 2-4x).
  const RefinementSteps steps = with_links(w, 8.0);
  const MapRefinement widened = refine_map(steps, w.truth, {}, slam_options(), on);
  const MapRefinement as_said = refine_map(steps, w.truth, {}, slam_options(), off);
  EXPECT_GT(widened.link_noise_scale, 10.0);
  EXPECT_EQ(as_said.link_noise_scale, 1.0);
  const double e_on = rmse(widened.step_poses, w.truth), e_off = rmse(as_said.step_poses, w.truth);
  EXPECT_LT(e_on, 0.6 * e_off) << e_on << " m against " << e_off << " m";
}

bool same_poses(const std::vector<Pose2>& a, const std::vector<Pose2>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].theta != b[i].theta) return false;
  return true;
}

TEST(MapRefinement, AGivenLinkNoiseScaleIsTakenAsItIsAndAMeasuredOneGivesTheSameResult) {
  // Links 8x noisier than they say, with the cars: the scale is measured well above 1.
  const World w = make_world(0.0);
  const RefinementSteps steps = with_links(w, 8.0);
  const MappingOptions on;
  const MapRefinement measured = refine_map(steps, w.truth, w.cars, slam_options(), on);
  ASSERT_GT(measured.link_noise_scale, 10.0);
  // The measured scale handed back (what the refinements after the map audit and the
  // duplicate merge do): the same solution, bit for bit, without measuring it again.
  const MapRefinement reused = refine_map(steps, w.truth, w.cars, slam_options(), on, {}, {},
                                          measured.fused_start, {}, {}, measured.link_noise_scale);
  EXPECT_EQ(reused.link_noise_scale, measured.link_noise_scale);
  EXPECT_TRUE(same_poses(reused.step_poses, measured.step_poses));
  EXPECT_TRUE(same_poses(reused.vehicles, measured.vehicles));
  // A scale of 1 given: the links as they say, as with the measuring off, not what the data
  // would have measured.
  MappingOptions off = on;
  off.refine_link_noise_max_scale = 1.0;
  const MapRefinement as_said = refine_map(steps, w.truth, w.cars, slam_options(), off);
  const MapRefinement given_one =
      refine_map(steps, w.truth, w.cars, slam_options(), on, {}, {}, std::nullopt, {}, {}, 1.0);
  EXPECT_EQ(given_one.link_noise_scale, 1.0);
  EXPECT_TRUE(same_poses(given_one.step_poses, as_said.step_poses));
  EXPECT_FALSE(same_poses(given_one.step_poses, measured.step_poses));
  // Where the scale is not measured (off), a given one is ignored: 1 as measured would be.
  const MapRefinement ignored =
      refine_map(steps, w.truth, w.cars, slam_options(), off, {}, {}, std::nullopt, {}, {}, 30.0);
  EXPECT_EQ(ignored.link_noise_scale, 1.0);
  EXPECT_TRUE(same_poses(ignored.step_poses, as_said.step_poses));
}

TEST(MapRefinement, TheMotionFactorsChoiceOfStartHandedBackGivesTheSameResult) {
  const World w = make_world(0.0);
  const RefinementSteps steps = with_links(w, 8.0);
  const MappingOptions on;
  const MapRefinement first = refine_map(steps, w.truth, w.cars, slam_options(), on);
  ASSERT_TRUE(first.motion_fused.has_value());
  EXPECT_EQ(*first.motion_fused, first.fused_start);
  // A start decided elsewhere (the loop search decides it at the links' own scale) is kept, and
  // the choice at the measured scale is still the motion factors' own.
  const MapRefinement told =
      refine_map(steps, w.truth, w.cars, slam_options(), on, {}, {}, !first.fused_start);
  EXPECT_EQ(told.fused_start, !first.fused_start);
  ASSERT_TRUE(told.motion_fused.has_value());
  EXPECT_EQ(*told.motion_fused, *first.motion_fused);
  // Given both the start and the scale, nothing is decided here.
  const MapRefinement given = refine_map(steps, w.truth, w.cars, slam_options(), on, {}, {},
                                         first.fused_start, {}, {}, first.link_noise_scale);
  EXPECT_FALSE(given.motion_fused.has_value());
  // From the refined path (the duplicate merge's refinement): the choice handed back gives the
  // solution of deciding it again, bit for bit (the dead-reckoned paths start at the first
  // pose, held fixed).
  const MapRefinement again = refine_map(steps, first.step_poses, first.vehicles, slam_options(),
                                         on, {}, {}, std::nullopt, {}, {}, first.link_noise_scale);
  const MapRefinement reused =
      refine_map(steps, first.step_poses, first.vehicles, slam_options(), on, {}, {},
                 first.motion_fused, {}, {}, first.link_noise_scale);
  EXPECT_EQ(reused.fused_start, again.fused_start);
  EXPECT_TRUE(same_poses(reused.step_poses, again.step_poses));
  EXPECT_TRUE(same_poses(reused.vehicles, again.vehicles));
}

}  // namespace
}  // namespace parkmap
