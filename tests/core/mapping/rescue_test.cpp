#include "core/mapping/rescue.h"

#include <gtest/gtest.h>

#include "core/geometry/angle.h"
#include "tests/core/mapping/hypothesis_helpers.h"

namespace parkmap {
namespace {

using test::hypothesis;

TEST(Rescue, RejectedHypothesesSimilarToAcceptedVehiclesAreRescued) {
  Detection d;
  d.hypotheses.push_back(hypothesis(10.0, 0.0, 0.0, true));           // accepted this scan
  d.hypotheses.push_back(hypothesis(5.1, 4.0, deg2rad(2.0), false));  // near known vehicle 7
  d.hypotheses.push_back(hypothesis(5.0, -6.0, kPi / 2, false));      // across known vehicle 8
  d.hypotheses.push_back(hypothesis(-20.0, 0.0, 0.0, false));         // nothing known there
  const std::vector<AcceptedVehicle> known = {{7, {Pose2(5.0, 4.0, 0.0), 4.5, 1.8}},
                                              {8, {Pose2(5.0, -6.0, 0.0), 4.5, 1.8}}};
  const auto r = rescue_rejected(d, known, 0.6);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].hypothesis, 1);
  EXPECT_EQ(r[0].id, 7);
  // f: shifted 0.1 along and turned 2 deg; g = 1 - sin(2 deg) = 0.965 is the smaller here.
  EXPECT_GT(r[0].similarity, 0.9);
  EXPECT_LE(r[0].similarity, 1.0 - std::sin(deg2rad(2.0)) + 1e-12);
  // A higher threshold than the similarity rescues nothing.
  EXPECT_TRUE(rescue_rejected(d, known, 0.99).empty());
}

TEST(Rescue, OneRescuePerKnownVehicleAndNoneOnTopOfAnAcceptedOne) {
  Detection d;
  d.hypotheses.push_back(hypothesis(5.4, 4.0, 0.0, false));  // less similar
  d.hypotheses.push_back(hypothesis(5.1, 4.0, 0.0, false));  // most similar
  d.hypotheses.push_back(hypothesis(20.0, 0.0, 0.0, true));
  d.hypotheses.push_back(hypothesis(20.2, 0.0, 0.0, false));  // the accepted car, seen twice
  const std::vector<AcceptedVehicle> known = {{7, {Pose2(5.0, 4.0, 0.0), 4.5, 1.8}},
                                              {9, {Pose2(20.0, 0.0, 0.0), 4.5, 1.8}}};
  const auto r = rescue_rejected(d, known, 0.6);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].hypothesis, 1);
  EXPECT_EQ(r[0].id, 7);
}

}  // namespace
}  // namespace parkmap
