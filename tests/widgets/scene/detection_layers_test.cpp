#include "widgets/scene/detection_layers.h"

#include <gtest/gtest.h>

namespace parkmap {
namespace {

Detection two_hypotheses() {
  Detection d;
  VehicleHypothesis a;
  a.box = OrientedBox{Pose2(5.0, 0.0, 0.0), 4.5, 1.8};
  a.inner_box = a.box.scaled(0.7);
  a.outer_box = a.box.scaled(1.3);
  a.accepted = true;
  a.support = 0.8;
  VehicleHypothesis r = a;
  r.box.pose = Pose2(5.0, 1.0, 0.0);  // overlapping, bigger outer box
  r.outer_box = r.box.scaled(3.0);
  r.accepted = false;
  r.reason = RejectReason::kSupportBelowThreshold;
  r.support = 0.1;
  d.hypotheses = {a, r};
  return d;
}

TEST(DetectionLayers, HypothesisAtPicksTheSmallestOuterBoxInTheWorld) {
  const Detection d = two_hypotheses();
  const Pose2 sensor(10.0, 20.0, kPi / 2);  // sensor x axis points along world +y
  // Sensor-frame (5, 0) is world (10, 25): inside both outer boxes, the accepted one is smaller.
  EXPECT_EQ(hypothesis_at(d, sensor, {10.0, 25.0}), 0);
  // Sensor-frame (5, 3.2) is world (6.8, 25): only in the rejected one's (3x) outer box.
  EXPECT_EQ(hypothesis_at(d, sensor, {6.8, 25.0}), 1);
  EXPECT_FALSE(hypothesis_at(d, sensor, {30.0, 0.0}).has_value());
  const OrientedBox w = to_world(d.hypotheses[0].box, sensor);
  EXPECT_NEAR(w.pose.x, 10.0, 1e-12);
  EXPECT_NEAR(w.pose.y, 25.0, 1e-12);
  EXPECT_NEAR(w.pose.theta, kPi / 2, 1e-12);
}

TEST(DetectionLayers, DescriptionsNameReasonAndSupport) {
  const Detection d = two_hypotheses();
  EXPECT_EQ(describe_hypothesis(d.hypotheses[0]).rfind("accepted, support 0.80", 0), 0u);
  EXPECT_NE(describe_hypothesis(d.hypotheses[1]).find("support below threshold"),
            std::string::npos);
  EXPECT_NE(describe_hypothesis(d.hypotheses[1]).find("support 0.10"), std::string::npos);
}

TEST(DetectionLayers, GatingBoxesDrawThreeBoxesPerHypothesisOfTheirKind) {
  const Detection d = two_hypotheses();
  PolyBuilder acc, rej, hyp;
  add_gating_boxes(acc, d, Pose2{}, true, 0.0);
  add_gating_boxes(rej, d, Pose2{}, false, 0.0);
  add_hypotheses(hyp, d, Pose2{}, 0.0);
  EXPECT_EQ(acc.line_count(), 3);
  EXPECT_EQ(rej.line_count(), 3);
  EXPECT_EQ(hyp.line_count(), 4);  // box + axis tick each
}

}  // namespace
}  // namespace parkmap
