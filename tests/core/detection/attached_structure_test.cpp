#include "core/detection/attached_structure.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/detection/vehicle_detector.h"
#include "tests/core/scan/synthetic_scan_helpers.h"

namespace parkmap {
namespace {

// A building face 9.84 m from the sensor, turned 13.4 deg (the campus preset's building C from
// its south-east corner, seed 1, scan 3250), from 6 m behind to 14 m ahead, and on it a box
// 4.5 m along it and `depth_m` deep whose far side is `standoff_m` from the face (0: an annex
// built onto it). Sensor at the origin facing +x, 1 deg beams as the preset's LMS.
constexpr double kTurn = 13.4 * kPi / 180.0;
Eigen::Vector2d on_face(double along_m, double out_m) {
  return Eigen::Rotation2Dd(kTurn) * Eigen::Vector2d(along_m, 9.84 - out_m);
}
test::SyntheticWorld face_with_box(double standoff_m, double depth_m, double face_from_m = -6.0) {
  test::SyntheticWorld w;
  w.add_wall(on_face(face_from_m, 0.0), on_face(14.0, 0.0));
  const Eigen::Vector2d c = on_face(6.24 + 2.25, standoff_m + 0.5 * depth_m);
  w.add_box(OrientedBox{Pose2(c.x(), c.y(), kTurn), 4.5, depth_m});
  return w;
}

VehicleDetector detector(double spacing_ratio) {
  StructureOptions s;
  s.attach_spacing_ratio = spacing_ratio;
  return VehicleDetector(VehicleModelOptions{}, SegmentationOptions{}, HistogramOptions{},
                         GatingOptions{}, s);
}

// The hypotheses of `d` whose box centre lies within 0.6 m of `at`: accepted ones, and whether
// one was rejected as attached.
std::pair<int, bool> near(const Detection& d, const Eigen::Vector2d& at) {
  int accepted = 0;
  bool attached = false;
  for (const auto& h : d.hypotheses) {
    if ((h.box.pose.translation() - at).norm() > 0.6) continue;
    accepted += h.accepted;
    attached = attached || h.reason == RejectReason::kAttached;
  }
  return {accepted, attached};
}

// The annex (4.5 m x 2.5 m, face_with_box(0, 2.5, face_from_m)) scanned at ten beam phases
// 0.1 deg apart: how often `baseline` accepts it, and how often the default detector does and
// names it attached.
struct OverPhases {
  int baseline_accepted = 0, accepted = 0, attached = 0;
};
OverPhases annex_over_phases(double face_from_m, VehicleDetector& baseline) {
  const Eigen::Vector2d car = on_face(6.24 + 2.25, 2.5 - 0.9);  // a car's box on its near faces
  VehicleDetector defaults = detector(StructureOptions{}.attach_spacing_ratio);
  OverPhases n;
  for (int phase = 0; phase < 10; ++phase) {
    const double start = -kPi / 2 + phase * 0.1 * kPi / 180.0;
    const LaserScan scan =
        test::ray_cast(face_with_box(0.0, 2.5, face_from_m), 181, start, kPi, 30.0, 0.005);
    n.baseline_accepted += near(baseline.detect(scan), car).first;
    const auto [a, named] = near(defaults.detect(scan), car);
    n.accepted += a;
    n.attached += named;
  }
  return n;
}

TEST(AttachedStructure, AnAnnexAgainstAFacadeIsAttachedAcrossTheBeamSpacingAtItsCorner) {
  // The campus preset's annex against building C seen from 8-12 m: its west face meets the
  // facade in a concave corner, and the two returns either side of it are each up to a beam
  // spacing (0.2-0.5 m here, 1 deg) from it, by where the beams happen to fall.
  VehicleDetector gap_only = detector(0.0);
  const OverPhases n = annex_over_phases(-6.0, gap_only);
  // With the gap at attach_gap_m alone (0.15 m) the corner's gap is too wide at some phases, and
  // the paper's gating and the other structure checks accept the annex as a vehicle there...
  EXPECT_GE(n.baseline_accepted, 1);
  // ... with the beam spacing allowed for, the facade continues the west face at every phase.
  EXPECT_EQ(n.accepted, 0);
  EXPECT_EQ(n.attached, 10);
}

TEST(AttachedStructure, AnAnnexWithLittleOfTheFacadeSeenIsBackedByIt) {
  // The same annex where the scan shows only 1.6 m of the facade beside it (the campus preset's
  // seed 2 round building C's corner, where the field of view ends): below attach_min_length_m,
  // but along the box's far long side, where a car's side is never seen.
  StructureOptions no_behind;
  no_behind.attach_behind_min_length_m = 0.0;
  VehicleDetector old_rule(VehicleModelOptions{}, SegmentationOptions{}, HistogramOptions{},
                           GatingOptions{}, no_behind);
  const OverPhases n = annex_over_phases(6.24 - 1.6, old_rule);
  EXPECT_GE(n.baseline_accepted, 5);
  EXPECT_EQ(n.accepted, 0);
  EXPECT_EQ(n.attached, 10);
}

// A box 4.5 m x 1.8 m at (4.25, 9.1) along x, seen from the origin: its near long side at
// y = 8.2 (beams 141-166), its seen short end at x = 2 (beams 166-169).
VehicleHypothesis seen_from_the_south(std::vector<Segment>& segments) {
  segments = {{{6.5, 8.2}, {2.0, 8.2}, 141, 166, 0}, {{2.0, 8.2}, {2.0, 10.0}, 166, 169, 0}};
  VehicleHypothesis h;
  h.box = OrientedBox{Pose2(4.25, 9.1, 0.0), 4.5, 1.8};
  h.filtered_segments = {0, 1};
  return h;
}

TEST(AttachedStructure, AShortSurfaceAlongTheFarSideBacksTheBox) {
  std::vector<Segment> segments;
  VehicleHypothesis h = seen_from_the_south(segments);
  segments.push_back({{2.05, 10.0}, {0.45, 10.0}, 170, 178, 0});  // from the short end's far corner
  const StructureOptions o;
  const Attachment a = attachment(h, segments, o);
  EXPECT_EQ(a.segment, 2);
  EXPECT_NEAR(a.length_m, 1.6, 1e-9);
  EXPECT_TRUE(a.behind);
  h.attached_m = a.length_m;
  h.attached_behind = a.behind;
  h.accepted = true;
  StructureOptions off = o;
  off.attach_behind_min_length_m = 0.0;  // held to attach_min_length_m: 1.6 < 2
  reject_attached(h, off);
  EXPECT_TRUE(h.accepted);
  reject_attached(h, o);
  EXPECT_FALSE(h.accepted);
  EXPECT_EQ(h.reason, RejectReason::kAttached);
}

TEST(AttachedStructure, ASurfaceElsewhereIsHeldToTheLongThreshold) {
  std::vector<Segment> segments;
  const StructureOptions o;
  // Across the axis from the long side's end (a wall beyond a car's nose) ...
  VehicleHypothesis h = seen_from_the_south(segments);
  segments.push_back({{6.55, 6.6}, {6.55, 8.15}, 130, 140, 0});
  Attachment a = attachment(h, segments, o);
  EXPECT_EQ(a.segment, 2);
  EXPECT_FALSE(a.behind);
  // ... or along the axis on the seen side (the side's own line, side_continuation.h).
  h = seen_from_the_south(segments);
  segments.push_back({{8.1, 8.2}, {6.55, 8.2}, 130, 140, 0});
  a = attachment(h, segments, o);
  EXPECT_EQ(a.segment, 2);
  EXPECT_FALSE(a.behind);
  h.attached_m = a.length_m;
  h.accepted = true;
  reject_attached(h, o);
  EXPECT_TRUE(h.accepted);
  EXPECT_DOUBLE_EQ(attach_length_threshold_m(false, o), o.attach_min_length_m);
  EXPECT_DOUBLE_EQ(attach_length_threshold_m(true, o), o.attach_behind_min_length_m);
}

TEST(AttachedStructure, ACarParkedInFrontOfAFacadeIsNotAttached) {
  // A 4.5 m x 1.8 m car 0.6 m in front of the same facade: beyond its corner the beams reach
  // the facade 0.6 m behind, more than a beam spacing plus attach_gap_m.
  const LaserScan scan = test::ray_cast(face_with_box(0.6, 1.8), 181, -kPi / 2, kPi, 30.0, 0.005);
  const Eigen::Vector2d car = on_face(6.24 + 2.25, 0.6 + 0.9);
  const Detection d = detector(StructureOptions{}.attach_spacing_ratio).detect(scan);
  EXPECT_EQ(near(d, car), std::make_pair(1, false));
  for (const auto& h : d.hypotheses) {
    if (h.accepted) {
      EXPECT_LT(h.attached_m, StructureOptions{}.attach_min_length_m);
    }
  }
}

TEST(AttachedStructure, TheLengthIsTheLongestSegmentThatContinuesOneOfTheHypothesisOwn) {
  // Three segments along consecutive beams: the hypothesis owns the middle one; the first ends
  // 0.1 m from it, the last 0.5 m.
  std::vector<Segment> segments(3);
  segments[0] = {{0.0, 10.0}, {2.0, 10.0}, 0, 10, 0};
  segments[1] = {{2.1, 10.0}, {2.1, 8.0}, 11, 20, 0};
  segments[2] = {{2.6, 8.0}, {6.6, 8.0}, 21, 40, 0};
  VehicleHypothesis h;
  h.filtered_segments = {1};
  StructureOptions o;
  o.attach_spacing_ratio = 0.0;
  EXPECT_DOUBLE_EQ(attachment(h, segments, o).length_m, 2.0);
  // The last segment's returns are 0.21 m apart, the middle one's 0.22 m: 0.15 + 0.22 < 0.5.
  o.attach_spacing_ratio = 1.0;
  EXPECT_DOUBLE_EQ(attachment(h, segments, o).length_m, 2.0);
  // Twice the spacing reaches it: 0.15 + 0.44 > 0.5.
  o.attach_spacing_ratio = 2.0;
  EXPECT_DOUBLE_EQ(attachment(h, segments, o).length_m, 4.0);
}

TEST(AttachedStructure, TheRecentScansShowHowLongTheAttachedSurfaceIs) {
  // This scan shows 1.5 m of a facade from a box's corner at (2, 10) before its field of view
  // ends; the recent scans saw the facade 6 m on, points every 0.1 m.
  const OrientedBox box{Pose2(4.25, 9.1, 0.0), 4.5, 1.8};
  const Segment seen{{2.0, 10.0}, {0.5, 10.0}, 170, 180, 0};
  std::vector<Eigen::Vector2d> points;
  for (double x = 2.0; x >= -4.0; x -= 0.1) points.push_back({x, 10.02});
  const StructureOptions o;
  EXPECT_NEAR(attached_in_context_m(seen, ContextPoints(points), box, o), 6.0, 0.15);
  // Without them, or with a gap in them wider than max_gap_m, it is as long as this scan shows.
  EXPECT_NEAR(attached_in_context_m(seen, ContextPoints(std::vector<Eigen::Vector2d>{}), box, o),
              1.5, 1e-9);
  std::erase_if(points, [](const Eigen::Vector2d& p) { return p.x() < 0.0 && p.x() > -0.5; });
  EXPECT_NEAR(attached_in_context_m(seen, ContextPoints(points), box, o), 2.0, 0.15);
}

}  // namespace
}  // namespace parkmap
