// The refinement's observations: re-centring a model-length view with the vehicle's measured
// length, and the seen end kept through keyframe folding (refinement_step.h).
#include "core/mapping/refinement_step.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/angle.h"

namespace parkmap {
namespace {

RefinementObservation model_length_view(int anchor_x, double theta) {
  RefinementObservation ob;
  ob.z = Eigen::Vector3d(10.0, 2.0, theta);
  ob.anchor_x = anchor_x;
  ob.length_m = 4.5;
  ob.length_measured = false;
  return ob;
}

TEST(Recentred, AModelLengthViewMovesByHalfTheLengthDifferenceAwayFromTheSeenEnd) {
  // Seen end at the box's +x end, axis 30 deg: a 6 m van's centre lies 0.75 m farther from that
  // end than the model's, i.e. 0.75 m towards -x along the axis.
  const double theta = kPi / 6;
  const Eigen::Vector3d z = recentred(model_length_view(+1, theta), 6.0);
  EXPECT_NEAR(z.x(), 10.0 - 0.75 * std::cos(theta), 1e-12);
  EXPECT_NEAR(z.y(), 2.0 - 0.75 * std::sin(theta), 1e-12);
  EXPECT_DOUBLE_EQ(z.z(), theta);
  // Seen at the -x end: the other way; a shorter vehicle: towards the seen end.
  const Eigen::Vector3d w = recentred(model_length_view(-1, theta), 6.0);
  EXPECT_NEAR(w.x(), 10.0 + 0.75 * std::cos(theta), 1e-12);
  const Eigen::Vector3d s = recentred(model_length_view(+1, 0.0), 3.9);
  EXPECT_NEAR(s.x(), 10.3, 1e-12);
}

TEST(Recentred, UnchangedWhereTheViewMeasuredOrSawNoEndOrTheLengthIsUnknown) {
  RefinementObservation measured = model_length_view(+1, 0.3);
  measured.length_measured = true;
  EXPECT_EQ(recentred(measured, 6.0), measured.z);
  const RefinementObservation no_end = model_length_view(0, 0.3);
  EXPECT_EQ(recentred(no_end, 6.0), no_end.z);
  const RefinementObservation ob = model_length_view(+1, 0.3);
  EXPECT_EQ(recentred(ob, 0.0), ob.z);
}

TEST(AppendRefinementStep, AFoldedViewKeepsItsSeenEndWhenItsAxisTurnsByPi) {
  // The keyframe's sensor turned by 10 deg from the folded step's: an axis of 85 deg becomes
  // 95 deg, normalised to -85 deg, so the seen +x end becomes the -x end. Re-centred, both
  // the folded view and the same view taken from the keyframe put the van at one place.
  MappingOptions options;
  options.refine_keyframe_m = 5.0;
  const SlamOptions slam;
  RefinementSteps steps;
  RefinementStep first;
  first.odometry = Pose2();
  steps.push_back(std::make_shared<const RefinementStep>(first));
  RefinementStep second;
  second.odometry = Pose2(0.5, 0.0, 0.1745);
  second.linked = true;
  second.observations.push_back(model_length_view(+1, 1.4835));  // 85 deg
  append_refinement_step(steps, second, slam, options);
  ASSERT_EQ(steps.size(), 1u);
  ASSERT_EQ(steps.back()->observations.size(), 1u);
  const RefinementObservation& folded = steps.back()->observations.front();
  EXPECT_LT(folded.z.z(), 0.0);
  EXPECT_EQ(folded.anchor_x, -1);
  // Re-centred in the keyframe's frame = the re-centred view moved there.
  const Eigen::Vector3d moved = recentred(folded, 6.0);
  const Eigen::Vector3d raw = recentred(second.observations.front(), 6.0);
  const Pose2 expected = Pose2(0.5, 0.0, 0.1745) * Pose2(raw.x(), raw.y(), raw.z());
  EXPECT_NEAR(moved.x(), expected.x, 1e-9);
  EXPECT_NEAR(moved.y(), expected.y, 1e-9);
}

}  // namespace
}  // namespace parkmap
