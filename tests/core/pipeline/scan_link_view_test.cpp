// The scan links and loop closures as the studio receives them (frame.h, scan_link_view.h,
// loop_closure_view.h): every update step's frame carries its own link with the matched scan
// at the filter's pose and the submap it was matched against; a scan without returns is a
// rejected link, listed in rejected_links; a refinement's closures are placed at its poses.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/pipeline/pipeline.h"
#include "core/sim/presets.h"
#include "core/sim/simulator.h"
#include "tests/core/pipeline/short_run.h"

namespace parkmap {
namespace {

SimulatedRun street(int scans) { return test::short_run("street", 1, scans); }

Params small_params() {
  Params p;
  p.slam.particles = 20;
  return p;
}

std::vector<std::shared_ptr<const Frame>> run(const std::vector<ScanRecord>& records,
                                              const Params& params, Pipeline* out = nullptr) {
  Pipeline local(params);
  Pipeline& pipeline = out ? *out : local;
  std::vector<std::shared_ptr<const Frame>> frames;
  for (const ScanRecord& r : records) frames.push_back(pipeline.step(r.scan, r.odometry));
  return frames;
}

double nearest(const std::vector<Eigen::Vector2d>& pts, const Eigen::Vector2d& q) {
  double best = 1e9;
  for (const auto& p : pts) best = std::min(best, (p - q).norm());
  return best;
}

TEST(ScanLinkView, EveryUpdateStepCarriesItsMatchAtTheFiltersPose) {
  const SimulatedRun sim = street(300);
  const Params params = small_params();
  const auto frames = run(sim.records, params);
  int updates = 0, accepted = 0;
  const ScanLinkView* previous = nullptr;
  for (const auto& f : frames) {
    ASSERT_TRUE(f->rejected_links);
    ASSERT_TRUE(f->scan_link) << f->index;  // scan 0 is an update step
    const ScanLinkView& v = *f->scan_link;
    if (!f->updated) {
      // Between update steps the last link is shared, not rebuilt.
      EXPECT_EQ(&v, previous) << f->index;
      EXPECT_LT(v.scan, f->index);
      continue;
    }
    previous = &v;
    ++updates;
    EXPECT_EQ(v.scan, f->index);
    EXPECT_EQ(v.robot_world.x, f->mean_pose.x);
    EXPECT_EQ(v.robot_world.theta, f->mean_pose.theta);
    // The matched scan: the scan's matched points at the filter's pose, exactly.
    const ScanPoints pts = extract_scan_points(*f->scan, params.scanmatch);
    ASSERT_EQ(v.scan_world.size(), pts.matched.size());
    for (size_t i = 0; i < pts.matched.size(); i += 17) {
      const Eigen::Vector2d w = f->mean_pose.transform(pts.matched[i]);
      EXPECT_NEAR(v.scan_world[i].x(), w.x(), 1e-12);
      EXPECT_NEAR(v.scan_world[i].y(), w.y(), 1e-12);
    }
    EXPECT_LE(v.submap_world.size(), ScanLinkView::kMaxSubmapPoints);
    if (f->index == 0) {
      EXPECT_EQ(v.match.status, ScanMatchStatus::kEmptySubmap);
      EXPECT_TRUE(v.submap_world.empty());  // only the first scan itself: left out
      continue;
    }
    if (!v.match.accepted()) continue;
    ++accepted;
    EXPECT_GE(v.match.score, params.scanmatch.min_score);
    EXPECT_LE(v.match.score, 1.0);
    EXPECT_TRUE(v.linked);
    // A good match: the scan lies on the submap it was matched against (placed by the match).
    ASSERT_FALSE(v.submap_world.empty());
    std::vector<double> d;
    for (size_t i = 0; i < v.scan_world.size(); i += 3)
      d.push_back(nearest(v.submap_world, v.scan_world[i]));
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    EXPECT_LT(d[d.size() / 2], 0.2) << f->index;
  }
  EXPECT_GT(updates, 20);
  EXPECT_GT(accepted, updates * 8 / 10);
  EXPECT_TRUE(frames.back()->rejected_links->empty());
}

TEST(ScanLinkView, AScanWithoutReturnsIsARejectedLinkOnTheList) {
  SimulatedRun sim = street(200);
  const Params params = small_params();
  // An update step well into the run (the update decision depends on the motion only).
  const auto clean = run(sim.records, params);
  int k = -1;
  for (int i = 120; i < 200 && k < 0; ++i)
    if (clean[static_cast<size_t>(i)]->updated) k = i;
  ASSERT_GT(k, 0);
  LaserScan& blank = sim.records[static_cast<size_t>(k)].scan;
  std::fill(blank.ranges_m.begin(), blank.ranges_m.end(), static_cast<float>(blank.max_range_m));
  blank.mark_valid_by_range();
  const auto frames = run(sim.records, params);
  const Frame& f = *frames[static_cast<size_t>(k)];
  ASSERT_TRUE(f.updated);
  ASSERT_TRUE(f.scan_link);
  EXPECT_EQ(f.scan_link->scan, k);
  EXPECT_EQ(f.scan_link->match.status, ScanMatchStatus::kTooFewPoints);
  EXPECT_TRUE(f.scan_link->rejected());
  EXPECT_FALSE(f.scan_link->linked);
  EXPECT_TRUE(f.scan_link->scan_world.empty());
  EXPECT_FALSE(f.scan_link->submap_world.empty());  // what it failed to match against
  EXPECT_EQ(*f.rejected_links, std::vector<int64_t>{k});
  EXPECT_TRUE(frames[static_cast<size_t>(k - 1)]->rejected_links->empty());
  // Shared by the later frames until the next rejection.
  EXPECT_EQ(frames.back()->rejected_links.get(), f.rejected_links.get());
}

TEST(LoopClosureView, ClosuresAndRefusalsAtTheRefinedPosesWithTheirSubmapOrigins) {
  MapRefinement r;
  for (int i = 0; i < 6; ++i) r.step_poses.emplace_back(i, 0.5 * i, 0.1 * i);
  LoopClosure kept;
  kept.from = 1;
  kept.to = 5;
  kept.from_scan = 10;
  kept.to_scan = 50;
  kept.score = 0.9;
  r.closures.push_back(kept);
  r.loops.refused.push_back({1, 4, 10, 40, 0.3, "low_score"});
  r.loops.refused.push_back({0, 3, 0, 30, 0.7, "ambiguous"});
  r.loops.refused.push_back({2, 9, 20, 90, 0.7, "ambiguous"});  // no such step: left out
  const auto v = make_loop_closure_view(r);
  ASSERT_EQ(v->links.size(), 3u);
  EXPECT_EQ(v->accepted_count(), 1);
  const auto& a = v->links[0];
  EXPECT_TRUE(a.accepted);
  EXPECT_TRUE(a.reason.empty());
  EXPECT_EQ(a.from.x, 1.0);
  EXPECT_EQ(a.to.y, 2.5);
  EXPECT_EQ(a.to_scan, 50);
  EXPECT_EQ(a.score, 0.9);
  EXPECT_FALSE(v->links[1].accepted);
  EXPECT_EQ(v->links[1].reason, "low_score");
  EXPECT_EQ(v->links[1].to.x, 4.0);
  EXPECT_EQ(v->links[2].reason, "ambiguous");
  // The older steps, each once, in step order.
  ASSERT_EQ(v->submap_origins.size(), 2u);
  EXPECT_EQ(v->submap_origins[0].x, 0.0);
  EXPECT_EQ(v->submap_origins[1].x, 1.0);
}

}  // namespace
}  // namespace parkmap
