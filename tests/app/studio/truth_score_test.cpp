// Truth in the studio (issue 21 item 1): a log's NAME.truth.json is loaded with it, every
// scan's detection is scored as `parkmap eval-detect` scores it, and the statistics panel's
// running scores over the whole log equal what the CLI prints for the same log and params. A
// detection option change re-scores the scan on screen at once, the whole log after the re-run.
#include "app/studio/truth_score.h"

#include <gtest/gtest.h>

#include <QFile>
#include <nlohmann/json.hpp>

#include <vtkPolyData.h>

#include "app/studio/frame_stats.h"
#include "app/studio/main_window.h"
#include "app/studio/pipeline_worker.h"
#include "app/studio/screenshot.h"
#include "core/io/params_json.h"
#include "core/sim/presets.h"
#include "core/sim/simulated_log.h"
#include "tests/app/studio/parkmap_cli.h"
#include "tests/app/studio/studio_test_helpers.h"
#include "tests/test_paths.h"
#include "tests/widgets/gui_test_env.h"
#include "widgets/scene_view.h"
#include "widgets/stats_view.h"
#include "widgets/time_plot.h"

namespace parkmap::studio {
namespace {

class TruthInTheStudio : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::temp_dir("truth_in_the_studio");
    SimOptions o;
    o.scans = 240;
    write_simulated_log(preset_layout("garage"), o, 1, dir_ + "/garage.log",
                        dir_ + "/garage.truth.json");
    // Not the defaults: "the same params" must mean something.
    params_.histogram.peak_threshold = 2.5;
    params_.gating.support_threshold = 0.1;
    params_.slam.particles = 30;
    save_params_file(dir_ + "/params.json", params_);
  }
  static std::string dir_;
  static Params params_;
};
std::string TruthInTheStudio::dir_;
Params TruthInTheStudio::params_;

// `parkmap eval-detect LOG TRUTH --params P --json`, the real executable.
nlohmann::json eval_detect(const std::string& dir) {
  const QString out =
      test::run_parkmap_cli({"eval-detect", QString::fromStdString(dir + "/garage.log"),
                             QString::fromStdString(dir + "/garage.truth.json"), "--params",
                             QString::fromStdString(dir + "/params.json"), "--json"},
                            120000);
  return nlohmann::json::parse(out.toStdString());
}

void expect_stage_equal(const StageStats& studio, const nlohmann::json& cli, const char* stage) {
  SCOPED_TRACE(stage);
  EXPECT_EQ(studio.hypotheses, cli.at("hypotheses").get<long>());
  EXPECT_EQ(studio.matched, cli.at("matched").get<long>());
  EXPECT_EQ(studio.seen, cli.at("seen").get<long>());
  EXPECT_EQ(studio.seen_matched, cli.at("seen_matched").get<long>());
  EXPECT_NEAR(studio.precision(), cli.at("precision").get<double>(), 1e-12);
  EXPECT_NEAR(studio.recall(), cli.at("recall").get<double>(), 1e-12);
  EXPECT_NEAR(studio.mean_centre_err_m(), cli.at("centre_err_m").get<double>(), 1e-9);
}

TEST(TruthScore, PositionErrorAgainstTheTruthTrajectory) {
  Truth truth;
  truth.trajectory = {{10.0, Pose2(0.0, 0.0, 0.0)}, {11.0, Pose2(2.0, 0.0, 0.0)}};
  // Halfway in time the truth is at (1, 0); a pose at (1, 0.3) is 0.3 m off.
  EXPECT_NEAR(position_error_m(truth, {10.5, Pose2(1.0, 0.3, 1.0)}), 0.3, 1e-12);
  EXPECT_NEAR(position_error_m(truth, {10.0, Pose2(3.0, 4.0, 0.0)}), 5.0, 1e-12);
  EXPECT_EQ(position_error_m(truth, {20.0, Pose2()}), -1.0);  // no truth pose then
}

TEST(TruthBeside, FindsNameTruthJsonBesideTheLog) {
  const std::string dir = test::temp_dir("truth_beside");
  for (const char* name : {"/a.truth.json", "/b.truth.json"}) {
    QFile f(QString::fromStdString(dir + name));
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  }
  const QString d = QString::fromStdString(dir);
  EXPECT_EQ(truth_beside(d + "/a.log"), d + "/a.truth.json");
  EXPECT_EQ(truth_beside(d + "/b.log.gz"), d + "/b.truth.json");
  EXPECT_TRUE(truth_beside(d + "/c.log").isEmpty());
}

TEST_F(TruthInTheStudio, RunningScoresEqualEvalDetect) {
  PARKMAP_REQUIRE_DISPLAY();  // FrameStats fills a StatsView (widgets)
  const nlohmann::json cli = eval_detect(dir_);
  ASSERT_EQ(cli.at("scans").get<long>(), 240);

  auto mailbox = std::make_shared<FrameMailbox>();
  PipelineWorker w(mailbox);
  w.set_params(params_, ParamEffect::kRerunLog);
  w.open_log(QString::fromStdString(dir_ + "/garage.log"));  // loads garage.truth.json
  ASSERT_TRUE(mailbox->latest().first && mailbox->latest().first->truth);
  w.flush_params();
  w.seek(239);
  const auto last = mailbox->latest().first;
  ASSERT_TRUE(last && last->history);
  EXPECT_EQ(last->index, 239);

  StatsView view;
  FrameStats stats;
  stats.show(view, *last);
  EXPECT_EQ(stats.running_scans(), 240);
  expect_stage_equal(stats.running_stage1(), cli.at("stage1"), "stage1");
  expect_stage_equal(stats.running_stage2(), cli.at("stage2"), "stage2");
  const StageStats& s2 = stats.running_stage2();
  ASSERT_GT(s2.matched, 100);  // a real run, not an empty one
  EXPECT_TRUE(view.value("run so far")
                  .startsWith(QStringLiteral("P %1 R %2")
                                  .arg(cli["stage2"]["precision"].get<double>(), 0, 'f', 3)
                                  .arg(cli["stage2"]["recall"].get<double>(), 0, 'f', 3)))
      << view.value("run so far").toStdString();
  EXPECT_TRUE(view.value("this scan").contains("matched")) << view.value("this scan").toStdString();
  EXPECT_FALSE(view.truth_plot()->isHidden());
  EXPECT_EQ(view.truth_plot()->sample_count(0), 240);
  // The trajectory against the truth: the frames coincide at the start, the run drifts a
  // little (a simulated garage lap with odometry noise).
  const auto samples = last->history->samples(0, 239);
  EXPECT_LT(samples.front().path_error_m, 0.05);
  EXPECT_GT(stats.path_rms_m(), 0.0);
  EXPECT_LT(stats.path_rms_m(), 2.0);
  EXPECT_TRUE(view.value("trajectory").contains("rms")) << view.value("trajectory").toStdString();
}

TEST_F(TruthInTheStudio, AnOptionChangeRescoresTheScanAtOnceAndTheRunAfterTheRerun) {
  auto mailbox = std::make_shared<FrameMailbox>();
  PipelineWorker w(mailbox);
  w.open_log(QString::fromStdString(dir_ + "/garage.log"));
  w.seek(120);
  const auto before = mailbox->latest().first;
  ASSERT_TRUE(before && before->score);
  ASSERT_GT(before->score->eval.stage2.hypotheses, 0);
  // Nothing can pass a support threshold of 2: no accepted box, nothing matched.
  Params strict;
  strict.gating.support_threshold = 2.0;
  w.set_params(strict, ParamEffect::kRedetect);
  const auto now = mailbox->latest().first;
  ASSERT_TRUE(now && now->score);
  EXPECT_FALSE(now->detection_is_current);
  EXPECT_EQ(now->score->eval.stage2.hypotheses, 0);
  EXPECT_EQ(now->score->errors.matched.size(), 0u);
  EXPECT_EQ(now->score->errors.missed.size(), static_cast<size_t>(now->score->eval.stage2.seen));
  // The history still holds the old run until the re-run; then every scan has no acceptance.
  w.flush_params();
  const auto rerun = mailbox->latest().first;
  ASSERT_TRUE(rerun && rerun->history);
  long accepted = 0;
  for (const RunSample& s : rerun->history->samples(0, 120)) {
    ASSERT_TRUE(s.scored);
    accepted += s.stage2.hypotheses;
  }
  EXPECT_EQ(accepted, 0);
}

TEST_F(TruthInTheStudio, TheWindowShowsTheTruthLayersAndPlot) {
  PARKMAP_REQUIRE_DISPLAY();
  MainWindow w(false);
  w.resize(1200, 800);
  w.show();
  w.open_log(QString::fromStdString(dir_ + "/garage.log"));
  QString error;
  ASSERT_TRUE(wait_for_frame(w, 0, 20000, &error)) << error.toStdString();
  w.seek(120);
  ASSERT_TRUE(wait_for_frame(w, 120, 20000, &error)) << error.toStdString();
  EXPECT_TRUE(w.log_traits().has_truth);
  EXPECT_TRUE(w.scene_view()->layer_drawn(LayerId::kTruth));
  EXPECT_TRUE(w.scene_view()->layer_drawn(LayerId::kTruthPath));
  EXPECT_GT(w.scene_view()->layer(LayerId::kTruthPath).data()->GetNumberOfCells(), 100);
  EXPECT_FALSE(w.stats_view()->truth_plot()->isHidden());
  EXPECT_TRUE(w.stats_view()->value("run so far").contains("over 121 scans"))
      << w.stats_view()->value("run so far").toStdString();
}

TEST(TruthInTheStudioErrors, ABadTruthFileIsReportedAndTheLogStillPlays) {
  const std::string dir = test::temp_dir("bad_truth");
  test::write_room_log(dir + "/room.log", 20);
  {
    QFile f(QString::fromStdString(dir + "/room.truth.json"));
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("{\"format\": \"parkmap.truth/1\", \"vehicles\": [");
  }
  auto mailbox = std::make_shared<FrameMailbox>();
  PipelineWorker w(mailbox);
  QStringList truth_errors, failures;
  QObject::connect(&w, &PipelineWorker::truth_failed, [&](const QString& m) { truth_errors << m; });
  QObject::connect(&w, &PipelineWorker::failed, [&](const QString& m) { failures << m; });
  w.open_log(QString::fromStdString(dir + "/room.log"));
  ASSERT_EQ(truth_errors.size(), 1);
  EXPECT_TRUE(truth_errors.front().contains("room.truth.json"))
      << truth_errors.front().toStdString();
  EXPECT_TRUE(failures.isEmpty());
  const auto f = mailbox->latest().first;
  ASSERT_TRUE(f);
  EXPECT_EQ(f->index, 0);
  EXPECT_FALSE(f->truth);
}

}  // namespace
}  // namespace parkmap::studio
