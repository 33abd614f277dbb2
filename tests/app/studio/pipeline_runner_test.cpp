// Random access over the pipeline: any order of frame_at gives the frames a straight run gives
// (checkpoints restore the exact state), and a catch-up can be interrupted and resumed.
#include "app/studio/pipeline_runner.h"

#include <gtest/gtest.h>

#include "tests/app/studio/studio_test_helpers.h"

namespace parkmap::studio {
namespace {

LoadedLog room_log(int scans) {
  LoadedLog log;
  for (int i = 0; i < scans; ++i) append_record(log, test::room_record(i));
  return log;
}

TEST(PipelineRunner, RandomAccessEqualsAStraightRun) {
  const LoadedLog log = room_log(450);
  Params p;
  p.slam.particles = 20;
  PipelineRunner straight(p);
  std::vector<Pose2> mean(450);
  for (int i = 0; i < 450; ++i) mean[static_cast<size_t>(i)] = straight.frame_at(log, i)->mean_pose;

  PipelineRunner runner(p);
  for (const int i : {420, 50, 300, 299, 449, 0, 201}) {
    const auto f = runner.frame_at(log, i);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->index, i);
    EXPECT_DOUBLE_EQ(f->mean_pose.x, mean[static_cast<size_t>(i)].x) << "scan " << i;
    EXPECT_DOUBLE_EQ(f->mean_pose.theta, mean[static_cast<size_t>(i)].theta) << "scan " << i;
  }
  EXPECT_FALSE(runner.frame_at(log, 450));
  EXPECT_FALSE(runner.frame_at(log, -1));
}

// With a reference map's structure (the room's walls, sampled every 5 cm, in the log's frame)
// every frame carries the tracking, and going back and forth (checkpoints) gives the tracking
// of a straight run.
TEST(PipelineRunner, TheTrackingInASavedMapSurvivesRandomAccess) {
  const LoadedLog log = room_log(200);
  std::vector<Eigen::Vector2d> walls;
  for (double x = test::kRoomX0; x <= test::kRoomX1; x += 0.05) {
    walls.emplace_back(x, test::kRoomY0);
    walls.emplace_back(x, test::kRoomY1);
  }
  for (double y = test::kRoomY0; y <= test::kRoomY1; y += 0.05) {
    walls.emplace_back(test::kRoomX0, y);
    walls.emplace_back(test::kRoomX1, y);
  }
  Params p;
  p.slam.particles = 20;
  const auto saved = saved_map_structure(walls, Pose2(), p.scanmatch);
  PipelineRunner straight(p);
  straight.set_saved_map(saved);
  std::vector<MapTracking> tracked(200);
  for (int i = 0; i < 200; ++i) {
    const auto f = straight.frame_at(log, i);
    ASSERT_TRUE(f->saved_tracking) << "scan " << i;
    tracked[static_cast<size_t>(i)] = *f->saved_tracking;
  }
  EXPECT_GT(tracked.back().steps, 5);
  EXPECT_GT(tracked.back().used, 0);

  PipelineRunner runner(p);
  runner.set_saved_map(saved);
  for (const int i : {180, 20, 120, 119, 199, 0, 75}) {
    const auto f = runner.frame_at(log, i);
    ASSERT_TRUE(f && f->saved_tracking);
    const MapTracking& want = tracked[static_cast<size_t>(i)];
    EXPECT_EQ(f->saved_tracking->used, want.used) << "scan " << i;
    EXPECT_EQ(f->saved_tracking->estimate.delta.x, want.estimate.delta.x) << "scan " << i;
    EXPECT_EQ(f->saved_tracking->run_to_saved.theta, want.run_to_saved.theta) << "scan " << i;
  }
  // No saved map: no tracking.
  runner.set_saved_map(nullptr);
  EXPECT_FALSE(runner.frame_at(log, 10)->saved_tracking);
}

TEST(PipelineRunner, ACatchUpStopsWhenAskedAndResumes) {
  const LoadedLog log = room_log(300);
  PipelineRunner runner;
  int calls = 0;
  const auto stopped = runner.frame_at(log, 299, [&](int done, int total) {
    EXPECT_EQ(total, 300);
    EXPECT_LE(done, total);
    return ++calls < 3;
  });
  EXPECT_FALSE(stopped);
  EXPECT_GT(runner.position(), 0);
  EXPECT_LT(runner.position(), 300);
  const int64_t steps_before = runner.steps_total();
  const auto f = runner.frame_at(log, 299);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->index, 299);
  // It went on from where it stopped, not from the start.
  EXPECT_EQ(runner.steps_total() - steps_before, 300 - steps_before);
}

TEST(PipelineRunner, ResetAppliesNewParams) {
  const LoadedLog log = room_log(5);
  Params p;
  p.slam.particles = 7;
  PipelineRunner runner(p);
  EXPECT_EQ(runner.frame_at(log, 4)->particles.size(), 7u);
  p.slam.particles = 13;
  runner.reset(p);
  EXPECT_EQ(runner.position(), 0);
  EXPECT_EQ(runner.frame_at(log, 4)->particles.size(), 13u);
}

}  // namespace
}  // namespace parkmap::studio
