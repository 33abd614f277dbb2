#include "core/mapping/confirmations.h"

#include <gtest/gtest.h>

#include "core/geometry/angle.h"
#include "tests/core/mapping/hypothesis_helpers.h"

namespace parkmap {
namespace {

using test::hypothesis;

TEST(Confirmations, AcceptedHypothesesConfirmTheKnownVehicleTheyFallOn) {
  const std::vector<AcceptedVehicle> known = {{7, {Pose2(5.0, 4.0, 0.0), 4.5, 1.8}},
                                              {3, {Pose2(5.0, -6.0, 0.0), 4.5, 1.8}},
                                              {9, {Pose2(5.0, 6.5, 0.0), 4.5, 1.8}}};
  Detection d;
  d.hypotheses.push_back(hypothesis(5.2, -6.0, deg2rad(1.0), true));  // on 3
  d.hypotheses.push_back(hypothesis(5.1, 4.2, 0.0, true));            // on 7 (9 is 2.3 m off)
  d.hypotheses.push_back(hypothesis(5.0, 6.5, 0.0, false));           // on 9, but rejected
  d.hypotheses.push_back(hypothesis(-20.0, 0.0, 0.0, true));          // nothing known there
  d.hypotheses.push_back(hypothesis(5.0, 4.0, kPi / 2, true));        // across 7: g = 0
  EXPECT_EQ(confirmed_vehicles(d, known, 0.6), (std::vector<int>{3, 7}));
  // Two accepted hypotheses on one vehicle confirm it once.
  d.hypotheses.push_back(hypothesis(5.3, 4.0, 0.0, true));
  EXPECT_EQ(confirmed_vehicles(d, known, 0.6), (std::vector<int>{3, 7}));
  // Shifted by 0.2 m, f = 1 - 0.2 / 4.5 = 0.956: above 0.9, below 0.99.
  Detection shifted;
  shifted.hypotheses.push_back(hypothesis(5.2, 4.0, 0.0, true));
  EXPECT_EQ(confirmed_vehicles(shifted, known, 0.9), (std::vector<int>{7}));
  EXPECT_TRUE(confirmed_vehicles(shifted, known, 0.99).empty());
}

TEST(Confirmations, EachHypothesisConfirmsItsMostSimilarVehicleOnly) {
  // Two known boxes 1 m apart along the axis: the hypothesis 0.2 m from the second confirms it.
  const std::vector<AcceptedVehicle> known = {{1, {Pose2(0.0, 0.0, 0.0), 4.5, 1.8}},
                                              {2, {Pose2(1.0, 0.0, 0.0), 4.5, 1.8}}};
  Detection d;
  d.hypotheses.push_back(hypothesis(0.8, 0.0, 0.0, true));
  EXPECT_EQ(confirmed_vehicles(d, known, 0.6), (std::vector<int>{2}));
}

TEST(Confirmations, CountPerId) {
  Confirmations c;
  EXPECT_EQ(c.of(4), 0);
  c.add(std::vector<int>{4, 10});
  c.add(std::vector<int>{4});
  EXPECT_EQ(c.of(4), 2);
  EXPECT_EQ(c.of(10), 1);
  EXPECT_EQ(c.of(5), 0);
  EXPECT_EQ(c.of(-1), 0);
  EXPECT_EQ(c.of(1000), 0);
  c.clear();
  EXPECT_EQ(c.of(4), 0);
}

}  // namespace
}  // namespace parkmap
