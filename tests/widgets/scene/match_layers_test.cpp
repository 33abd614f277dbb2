// The scan-match and loop-closure layer builders (widgets/scene/match_layers.h) on constructed
// views: what is drawn, in which colour, and that a rejected match is drawn apart.
#include "widgets/scene/match_layers.h"

#include <gtest/gtest.h>

#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include "widgets/palette.h"

namespace parkmap {
namespace {

// The RGBA of every point of `b`'s polydata.
std::vector<QColor> colors(const PolyBuilder& b) {
  const auto poly = b.build();
  auto* c = vtkUnsignedCharArray::SafeDownCast(poly->GetPointData()->GetScalars());
  std::vector<QColor> out;
  for (vtkIdType i = 0; c && i < c->GetNumberOfTuples(); ++i) {
    out.emplace_back(c->GetTypedComponent(i, 0), c->GetTypedComponent(i, 1),
                     c->GetTypedComponent(i, 2), c->GetTypedComponent(i, 3));
  }
  return out;
}

int count(const std::vector<QColor>& cs, const QColor& c) {
  return static_cast<int>(std::count(cs.begin(), cs.end(), c));
}

ScanLinkView link(ScanMatchStatus status) {
  ScanLinkView v;
  v.scan = 7;
  v.match.status = status;
  v.robot_world = Pose2(1.0, 2.0, 0.0);
  v.scan_world = {{3.0, 2.0}, {3.0, 2.5}, {3.0, 3.0}};
  v.submap_world = {{3.05, 2.0}, {3.05, 2.5}, {3.05, 3.0}, {3.05, 3.5}};
  return v;
}

TEST(MatchLayers, AnAcceptedMatchIsTheSubmapFaintAndTheScanOverIt) {
  PolyBuilder b;
  add_scan_link(b, link(ScanMatchStatus::kAccepted), 0.5);
  EXPECT_EQ(b.vertex_count(), 7);
  EXPECT_EQ(b.line_count(), 0);
  const auto cs = colors(b);
  EXPECT_EQ(count(cs, palette::submap_points()), 4);
  EXPECT_EQ(count(cs, palette::matched_scan()), 3);
  EXPECT_LT(palette::submap_points().alpha(), 255);  // faint
}

TEST(MatchLayers, ARejectedMatchIsRedWithARingAroundTheRobot) {
  for (const auto status : {ScanMatchStatus::kLowScore, ScanMatchStatus::kTooFewPoints}) {
    PolyBuilder b;
    ScanLinkView v = link(status);
    if (status == ScanMatchStatus::kTooFewPoints) v.scan_world.clear();
    add_scan_link(b, v, 0.5, 1.5);
    const auto cs = colors(b);
    EXPECT_EQ(count(cs, palette::matched_scan()), 0);
    EXPECT_EQ(b.line_count(), 1);  // the ring
    // The ring's points plus the scan's, all red.
    EXPECT_EQ(count(cs, palette::rejected_match()), b.point_count() - 4);
  }
  // Neither the first scan of a submap nor a degenerate match is a rejection.
  for (const auto status : {ScanMatchStatus::kEmptySubmap, ScanMatchStatus::kDegenerate}) {
    PolyBuilder b;
    add_scan_link(b, link(status), 0.5);
    EXPECT_EQ(b.line_count(), 0);
  }
}

TEST(MatchLayers, LoopClosuresAreLinesByOutcomeAndOriginsAreSquares) {
  LoopClosureView v;
  v.links.push_back({Pose2(0, 0, 0), Pose2(10, 0, 0), 1, 50, 0.8, true, ""});
  v.links.push_back({Pose2(0, 5, 0), Pose2(10, 5, 0), 2, 60, 0.3, false, "low_score"});
  v.links.push_back({Pose2(0, 9, 0), Pose2(10, 9, 0), 3, 70, 0.7, false, "ambiguous"});
  v.submap_origins = {Pose2(0, 0, 0), Pose2(0, 5, 0), Pose2(0, 9, 0)};
  EXPECT_EQ(v.accepted_count(), 1);
  PolyBuilder b;
  add_loop_closures(b, v, 0.5, 0.8);
  EXPECT_EQ(b.line_count(), 3 + 3);
  const auto cs = colors(b);
  EXPECT_EQ(count(cs, palette::loop_accepted()), 2);
  EXPECT_EQ(count(cs, palette::loop_refused()), 4);
  EXPECT_EQ(count(cs, palette::submap_origin()), 3 * 4);
}

}  // namespace
}  // namespace parkmap
