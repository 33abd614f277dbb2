// PipelineWorker driven directly (no thread): opening, seeking, stepping and re-detection
// publish the right frames into the mailbox.
#include "app/studio/pipeline_worker.h"

#include <gtest/gtest.h>

#include <QSignalSpy>

#include "core/io/log_open.h"
#include "core/revisit/structure_points.h"
#include "core/sim/presets.h"
#include "core/sim/simulated_log.h"
#include "tests/app/studio/studio_test_helpers.h"

namespace parkmap::studio {
namespace {

// A worker with loop.online_every_steps `online_every_steps` showing the first `scans` scans of
// the simulated garage drive (written to a fresh folder named `name`); returns the log's path.
std::string open_garage(PipelineWorker& w, const std::string& name, int scans,
                        int online_every_steps) {
  const std::string dir = test::temp_dir(name);
  SimOptions o;
  o.scans = scans;
  write_simulated_log(preset_layout("garage"), o, 1, dir + "/garage.log", dir + "/truth.json");
  Params p;
  p.loop.online_every_steps = online_every_steps;
  w.set_params(p, ParamEffect::kRerunLog);
  w.open_log(QString::fromStdString(dir + "/garage.log"));
  return dir + "/garage.log";
}

class PipelineWorkerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    log_ = test::temp_dir(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
           "/room.log";
    test::write_room_log(log_, 30);
  }
  std::shared_ptr<const StudioFrame> latest() const { return mailbox_->latest().first; }

  std::string log_;
  std::shared_ptr<FrameMailbox> mailbox_ = std::make_shared<FrameMailbox>();
};

TEST_F(PipelineWorkerTest, OpeningALogPublishesScanZeroWithItsDetection) {
  PipelineWorker w(mailbox_);
  QSignalSpy opened(&w, &PipelineWorker::log_opened);
  w.open_log(QString::fromStdString(log_));
  ASSERT_EQ(opened.count(), 1);
  EXPECT_EQ(opened.at(0).at(1).toInt(), 30);
  ASSERT_TRUE(latest());
  EXPECT_EQ(latest()->index, 0);
  EXPECT_EQ(latest()->scan_count, 30);
  ASSERT_TRUE(latest()->detection);
  EXPECT_EQ(latest()->detection->beam_cluster.size(), 181u);
  EXPECT_GT(latest()->detection->segments.size(), 0u);  // the room's walls
}

TEST_F(PipelineWorkerTest, SeekAndStepPublishThatScan) {
  PipelineWorker w(mailbox_);
  w.open_log(QString::fromStdString(log_));
  w.seek(17);
  EXPECT_EQ(latest()->index, 17);
  EXPECT_NEAR(latest()->record->odometry->pose.x, 8.5, 1e-3);
  EXPECT_NEAR(latest()->robot_world.x, 8.5, 0.1);  // the SLAM mean, within odometry noise
  ASSERT_TRUE(latest()->pipeline);
  EXPECT_EQ(latest()->pipeline->index, 17);
  EXPECT_NEAR(latest()->t_s - latest()->t0_s, 1.7, 1e-6);
  w.step(-5);
  EXPECT_EQ(latest()->index, 12);
  w.seek(1000);  // clamped
  EXPECT_EQ(latest()->index, 29);
  EXPECT_EQ(w.current_index(), 29);
}

// The last scan of a log shows the final map, refined over the whole run (what File > Export
// writes); every other scan the live merge (with the online solves off).
TEST(PipelineWorkerFinalMap, TheLastScanShowsTheRefinedMap) {
  auto mailbox = std::make_shared<FrameMailbox>();
  PipelineWorker w(mailbox);
  open_garage(w, "final_map", 300, 0);
  w.seek(298);
  const auto before = mailbox->latest().first;
  ASSERT_TRUE(before && before->pipeline && before->pipeline->map);
  w.seek(299);
  const auto last = mailbox->latest().first;
  ASSERT_TRUE(last && last->pipeline && last->pipeline->map);
  EXPECT_EQ(last->index, 299);
  const VehicleMap exported = w.build_map();
  const VehicleMap& shown = *last->pipeline->map;
  ASSERT_FALSE(shown.vehicles.empty());
  ASSERT_EQ(shown.vehicles.size(), exported.vehicles.size());
  for (size_t i = 0; i < shown.vehicles.size(); ++i) {
    EXPECT_EQ(shown.vehicles[i].pose.x, exported.vehicles[i].pose.x);
    EXPECT_EQ(shown.vehicles[i].pose.y, exported.vehicles[i].pose.y);
  }
  // The live merge of the same scan differs: the refinement moved the vehicles.
  double moved = 0.0;
  for (size_t i = 0; i < shown.vehicles.size() && i < before->pipeline->map->vehicles.size(); ++i)
    moved = std::max(moved, (shown.vehicles[i].pose.translation() -
                             before->pipeline->map->vehicles[i].pose.translation())
                                .norm());
  EXPECT_GT(moved, 1e-4);
}

// Before the last scan, a seek shows the pose graph solved up to that scan (issue 18's online
// solves): the map, grid and closures of the pipeline's state there refined as at the end of a
// run, and the scan drawn where the corrected path puts it.
TEST(PipelineWorkerOnline, ASeekShowsThePoseGraphOfTheScansUpToIt) {
  auto mailbox = std::make_shared<FrameMailbox>();
  PipelineWorker w(mailbox);
  // 400 scans of the garage are some 20 update steps.
  const std::string path = open_garage(w, "online_map", 400, 5);
  w.seek(250);
  const auto shown = mailbox->latest().first;
  ASSERT_TRUE(shown && shown->pipeline && shown->online);
  EXPECT_EQ(shown->online->scans, 251);
  EXPECT_EQ(shown->pipeline->map, shown->online->map);
  EXPECT_TRUE(shown->pipeline->grid);
  EXPECT_TRUE(shown->pipeline->loop_closures);
  // The same log run to scan 250 by a pipeline of its own, refined at its end.
  LoadedLog log = load_all(*open_log(path));
  Params p;
  p.loop.online_every_steps = 5;
  Pipeline alone(p);
  for (int i = 0; i <= 250; ++i)
    alone.step(log.records[static_cast<size_t>(i)]->scan,
               log.records[static_cast<size_t>(i)]->odometry);
  const VehicleMap refined = alone.build_map();
  ASSERT_EQ(shown->online->map->vehicles.size(), refined.vehicles.size());
  for (size_t i = 0; i < refined.vehicles.size(); ++i)
    EXPECT_EQ(shown->online->map->vehicles[i].pose.x, refined.vehicles[i].pose.x);
  const Pose2 end = refined.trajectory.back().pose;
  EXPECT_NEAR(shown->robot_world.x, end.x, 1e-9);
  EXPECT_NEAR(shown->robot_world.y, end.y, 1e-9);
  // Stepping back before the solve's scans: it no longer applies, and the state there is
  // solved anew.
  w.step(-200);
  const auto back = mailbox->latest().first;
  ASSERT_TRUE(back && back->online);
  EXPECT_EQ(back->index, 50);
  EXPECT_EQ(back->online->scans, 51);
}

TEST_F(PipelineWorkerTest, NewParamsRedetectTheCurrentScan) {
  PipelineWorker w(mailbox_);
  w.open_log(QString::fromStdString(log_));
  w.seek(5);
  const auto before = latest();
  Params p;
  p.segmentation.min_points = 100;  // no wall piece has that many points: no segments
  w.set_params(p, ParamEffect::kRedetect);
  const auto after = latest();
  ASSERT_NE(before.get(), after.get());
  EXPECT_EQ(after->index, 5);
  EXPECT_GT(before->detection->segments.size(), 0u);
  EXPECT_LT(after->detection->segments.size(), before->detection->segments.size());
}

TEST_F(PipelineWorkerTest, AMissingLogFailsWithItsName) {
  PipelineWorker w(mailbox_);
  QSignalSpy failed(&w, &PipelineWorker::failed);
  w.open_log("/nonexistent/dir/x.log");
  ASSERT_EQ(failed.count(), 1);
  EXPECT_TRUE(failed.at(0).at(0).toString().contains("/nonexistent/dir/x.log"));
  EXPECT_FALSE(latest());
}

TEST_F(PipelineWorkerTest, LivePushesAreShownWhenFollowing) {
  PipelineWorker w(mailbox_);
  w.open_live("live");
  w.push_record(test::room_record(0));
  EXPECT_EQ(latest()->index, 0);
  w.push_record(test::room_record(1));  // paused: the log grows, the view stays
  EXPECT_EQ(w.scan_count(), 2);
  EXPECT_EQ(latest()->index, 0);
}

}  // namespace
}  // namespace parkmap::studio

namespace parkmap::studio {
namespace {

TEST(PipelineWorkerParams, SlamChangesRerunTheLogToTheScanShown) {
  const std::string log = test::temp_dir("worker_rerun") + "/room.log";
  test::write_room_log(log, 30);
  auto mailbox = std::make_shared<FrameMailbox>();
  PipelineWorker w(mailbox);
  w.open_log(QString::fromStdString(log));
  w.seek(20);
  EXPECT_EQ(mailbox->latest().first->pipeline->particles.size(),
            static_cast<size_t>(Params{}.slam.particles));
  Params p;
  p.slam.particles = 9;
  w.set_params(p, ParamEffect::kRerunLog);
  EXPECT_TRUE(w.rerun_pending());  // waits for the changes to settle
  w.flush_params();
  EXPECT_FALSE(w.rerun_pending());
  const auto f = mailbox->latest().first;
  EXPECT_EQ(f->index, 20);
  ASSERT_TRUE(f->pipeline);
  EXPECT_EQ(f->pipeline->particles.size(), 9u);
  EXPECT_EQ(f->pipeline->index, 20);
  EXPECT_TRUE(f->detection_is_current);
}

}  // namespace
}  // namespace parkmap::studio

namespace parkmap::studio {
namespace {

// A live session (a serial scanner's records pushed as they come) with a reference map open:
// the same tracking as a log's. The first visit of the garage replayed live against its own
// structure is tracked at almost every step, with a transform close to the identity.
TEST(PipelineWorkerReference, ALiveSessionIsTrackedInTheReference) {
  const std::string dir = test::temp_dir("worker_reference");
  SimOptions o;
  o.scans = 300;
  write_simulated_log(preset_layout("garage"), o, 1, dir + "/garage.log", dir + "/truth.json");
  Pipeline first{Params{}};
  for (auto source = open_log(dir + "/garage.log"); auto r = source->next();)
    first.step(r->scan, r->odometry);
  const VehicleMap map = first.build_map();
  auto points = std::make_shared<const std::vector<Eigen::Vector2d>>(
      structure_points(first.refinement_steps(), map.trajectory));

  auto mailbox = std::make_shared<FrameMailbox>();
  PipelineWorker w(mailbox);
  w.open_live("live");
  w.set_reference(points);
  for (auto source = open_log(dir + "/garage.log"); auto r = source->next();)
    w.push_record(std::move(*r));
  w.seek(w.scan_count() - 1);
  const auto last = mailbox->latest().first;
  ASSERT_TRUE(last && last->pipeline && last->pipeline->saved_tracking);
  const MapTracking& t = *last->pipeline->saved_tracking;
  EXPECT_GT(t.steps, 10);
  EXPECT_GT(t.used, 0.9 * t.steps) << t.used << " of " << t.steps;
  EXPECT_LT(std::hypot(t.run_to_saved.x, t.run_to_saved.y), 0.1);
  EXPECT_EQ(last->pipeline->saved_transforms.back().pose.x, t.run_to_saved.x);
  // Without a reference the frames carry no tracking.
  w.set_reference(nullptr);
  w.seek(w.scan_count() - 2);
  ASSERT_TRUE(mailbox->latest().first->pipeline);
  EXPECT_FALSE(mailbox->latest().first->pipeline->saved_tracking.has_value());
}

}  // namespace
}  // namespace parkmap::studio
