#include "widgets/scene/truth_layers.h"

#include <gtest/gtest.h>

namespace parkmap {
namespace {

TEST(TruthLayers, MatchedFalseAndDashedMissed) {
  Detection d;
  VehicleHypothesis h;
  h.box = OrientedBox{Pose2(5.0, 0.0, 0.0), 4.5, 1.8};
  h.accepted = true;
  d.hypotheses = {h, h};
  d.hypotheses[1].box.pose = Pose2(5.0, 8.0, 0.0);
  const std::vector<OrientedBox> truth = {h.box, OrientedBox{Pose2(-5.0, 0.0, 0.0), 4.5, 1.8}};
  DetectionErrors e;
  e.matched = {{0, 0}};
  e.false_accepted = {1};
  e.missed = {1};
  PolyBuilder b;
  add_truth_scores(b, d, truth, e, Pose2{}, 0.0);
  // Matched: one outline; false: an outline and a cross; missed: dashes of 0.3 m every 0.6 m,
  // 8 on each 4.5 m side and 3 on each 1.8 m side.
  EXPECT_EQ(b.line_count(), 1 + 3 + 2 * (8 + 3));
  PolyBuilder none;
  add_truth_scores(none, d, truth, DetectionErrors{}, Pose2{}, 0.0);
  EXPECT_EQ(none.line_count(), 0);
}

TEST(TruthLayers, DashesCoverHalfOfEachSide) {
  PolyBuilder b;
  add_dashed_box(b, OrientedBox{Pose2(0.0, 0.0, 0.3), 2.4, 1.2}, QColor(0, 0, 0), 0.3, 0.0);
  EXPECT_EQ(b.line_count(), 2 * (4 + 2));  // 2.4 / 0.6 and 1.2 / 0.6 dashes
}

TEST(TruthLayers, ErrorPathSkipsUnknownErrors) {
  PolyBuilder b;
  const std::vector<Eigen::Vector2d> pts = {{0, 0}, {1, 0}, {2, 0}, {3, 0}};
  add_error_path(b, pts, {0.0, 0.2, -1.0, 3.0}, 1.0, 0.0);
  EXPECT_EQ(b.line_count(), 2);  // the segment into the unknown error is left out
}

}  // namespace
}  // namespace parkmap
