// Tools > Tune (issue 21 item 3): the search of `parkmap tune` on the open log and its truth, in
// the background. From a bad start (a support threshold far too high) the best trial beats the
// start; Cancel keeps a shorter result; the window's Apply sets the parameters panel and Undo
// restores it; without a truth the action is disabled and says why.
#include "app/studio/tune_session.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QElapsedTimer>
#include <QLabel>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <iostream>

#include "app/studio/main_window.h"
#include "app/studio/screenshot.h"
#include "app/studio/tune_dialog.h"
#include "core/io/log_open.h"
#include "core/sim/presets.h"
#include "core/sim/simulated_log.h"
#include "tests/app/studio/studio_test_helpers.h"
#include "tests/widgets/gui_test_env.h"
#include "widgets/palette.h"
#include "widgets/param_panel.h"

namespace parkmap::studio {
namespace {

class TuneInTheStudio : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::temp_dir("tune_in_the_studio");
    SimOptions o;
    o.scans = 120;
    write_simulated_log(preset_layout("garage"), o, 1, dir_ + "/garage.log",
                        dir_ + "/garage.truth.json");
  }
  // A start a user could have (as tests/app/cli/tune_test.cpp): stage 2 rejects most cars.
  static Params bad_params() {
    Params p;
    p.gating.support_threshold = 0.28;
    return p;
  }
  static TuneInput input() {
    TuneInput in;
    auto source = parkmap::open_log(dir_ + "/garage.log");
    in.log = load_all(*source);
    in.truth = std::make_shared<const Truth>(load_truth_file(dir_ + "/garage.truth.json"));
    in.truth_name = "garage.truth.json";
    in.base = bad_params();
    return in;
  }
  static TuneRequest request(int budget) {
    TuneRequest r;
    r.budget = budget;
    r.jobs = 2;
    return r;
  }
  static std::string dir_;
};
std::string TuneInTheStudio::dir_;

// Runs the event loop until `session` is not running (false on timeout).
bool wait_done(const TuneSession& session, int timeout_ms) {
  QElapsedTimer t;
  t.start();
  while (session.running() && t.elapsed() < timeout_ms) QTest::qWait(20);
  return !session.running();
}

TEST_F(TuneInTheStudio, TheBestTrialBeatsABadStart) {
  PARKMAP_REQUIRE_DISPLAY();
  TuneSession session;
  QSignalSpy progress(&session, &TuneSession::progress);
  QSignalSpy finished(&session, &TuneSession::finished);
  QSignalSpy started(&session, &TuneSession::started);
  ASSERT_TRUE(session.start(input(), request(14)));
  EXPECT_TRUE(session.running());
  EXPECT_FALSE(session.start(input(), request(14)));  // one search at a time
  ASSERT_TRUE(wait_done(session, 120000));
  ASSERT_EQ(finished.size(), 1);
  EXPECT_FALSE(finished.front().front().toBool());  // not stopped
  ASSERT_EQ(started.size(), 1);
  EXPECT_EQ(started.front().at(1).toInt(), 120);  // scans
  ASSERT_EQ(progress.size(), 14);
  EXPECT_EQ(progress.back().at(0).toInt(), 14);
  EXPECT_EQ(progress.back().at(1).toInt(), 14);

  const TuneOutcome* o = session.outcome();
  ASSERT_NE(o, nullptr);
  ASSERT_EQ(o->trials.size(), 14u);
  EXPECT_FALSE(o->stopped);
  EXPECT_NEAR(o->start_params.gating.support_threshold, 0.28, 1e-12);
  EXPECT_GT(o->best_score().f1, o->start().f1 + 0.05);
  EXPECT_DOUBLE_EQ(progress.back().at(3).toDouble(), o->best_score().objective);
  EXPECT_DOUBLE_EQ(progress.back().at(4).toDouble(), o->start().objective);
  EXPECT_LT(o->best_params.gating.support_threshold, 0.28);
  bool moved_threshold = false;
  for (const MovedOption& m : o->moved) {
    if (m.name == "gating.support_threshold") {
      moved_threshold = true;
      EXPECT_NEAR(m.from, 0.28, 1e-12);
      EXPECT_DOUBLE_EQ(m.to, o->best_params.gating.support_threshold);
    }
  }
  EXPECT_TRUE(moved_threshold);
  // The start's score is what the CLI's evaluator gives those params (the same code).
  TuneEvaluator e(TuneSet::kDetection, TuneObjectiveOptions{});
  TuneInput in = input();
  LoadedLogSource source(in.log);
  e.add_log(source, *in.truth, in.truth_name, in.base);
  EXPECT_DOUBLE_EQ(e.score(o->start_params, 1).f1, o->start().f1);
}

TEST_F(TuneInTheStudio, CancelKeepsTheBestSoFar) {
  PARKMAP_REQUIRE_DISPLAY();
  TuneSession session;
  ASSERT_TRUE(session.start(input(), request(200)));
  QElapsedTimer t;
  t.start();
  while (session.trials_done() < 3 && t.elapsed() < 60000) QTest::qWait(10);
  ASSERT_GE(session.trials_done(), 3);
  session.cancel();
  ASSERT_TRUE(wait_done(session, 30000));
  const TuneOutcome* o = session.outcome();
  ASSERT_NE(o, nullptr);
  EXPECT_TRUE(o->stopped);
  EXPECT_GE(o->trials.size(), 3u);
  EXPECT_LT(o->trials.size(), 200u);
  EXPECT_GE(o->best_score().objective, o->start().objective);
}

// The slam set scores the final map and the trajectory (as `parkmap tune --tune slam`).
TEST_F(TuneInTheStudio, TheSlamSetScoresTheMapAndTrajectory) {
  PARKMAP_REQUIRE_DISPLAY();
  TuneSession session;
  TuneRequest r = request(3);
  r.set = TuneSet::kSlam;
  ASSERT_TRUE(session.start(input(), r));
  ASSERT_TRUE(wait_done(session, 120000));
  const TuneOutcome* o = session.outcome();
  ASSERT_NE(o, nullptr);
  EXPECT_EQ(o->set, TuneSet::kSlam);
  EXPECT_EQ(o->trials.size(), 3u);
  EXPECT_GT(o->start().trajectory_rmse_m, 0.0);
  EXPECT_GT(o->start().recall, 0.0);
  EXPECT_TRUE(describe_score(o->start(), o->set).contains("trajectory RMSE"));
  EXPECT_FALSE(describe_score(o->start(), TuneSet::kDetection).contains("trajectory"));
}

TEST_F(TuneInTheStudio, WithoutTruthItFailsSayingWhy) {
  PARKMAP_REQUIRE_DISPLAY();
  TuneSession session;
  QSignalSpy failed(&session, &TuneSession::failed);
  TuneInput in = input();
  in.truth = nullptr;
  ASSERT_TRUE(session.start(std::move(in), request(5)));
  ASSERT_TRUE(wait_done(session, 30000));
  ASSERT_EQ(failed.size(), 1);
  EXPECT_TRUE(failed.front().front().toString().contains("truth"));
  EXPECT_EQ(session.outcome(), nullptr);
}

TEST_F(TuneInTheStudio, DestroyingARunningSessionStopsItsSearch) {
  PARKMAP_REQUIRE_DISPLAY();
  auto session = std::make_unique<TuneSession>();
  ASSERT_TRUE(session->start(input(), request(200)));
  QElapsedTimer t;
  t.start();
  while (session->trials_done() < 1 && t.elapsed() < 60000) QTest::qWait(10);
  ASSERT_GE(session->trials_done(), 1);
  t.restart();
  session.reset();  // joins its thread: the trial in progress ends at its next scan
  EXPECT_LT(t.elapsed(), 5000);
  QTest::qWait(50);  // reports still queued went with the session
}

TEST(TuneInTheWindow, TheActionIsDisabledWithoutATruthAndSaysWhy) {
  PARKMAP_REQUIRE_DISPLAY();
  const std::string dir = test::temp_dir("tune_no_truth");
  test::write_room_log(dir + "/room.log", 10);
  MainWindow w(false);
  w.show();
  EXPECT_FALSE(w.tune_action()->isEnabled());
  w.open_log(QString::fromStdString(dir + "/room.log"));
  QString error;
  ASSERT_TRUE(wait_for_frame(w, 0, 20000, &error)) << error.toStdString();
  EXPECT_FALSE(w.tune_action()->isEnabled());
  EXPECT_TRUE(w.tune_action()->toolTip().contains("truth"))
      << w.tune_action()->toolTip().toStdString();
  EXPECT_FALSE(w.undo_tune_action()->isEnabled());
}

TEST_F(TuneInTheStudio, TheDialogShowsProgressAndApplyAndUndoSetThePanel) {
  PARKMAP_REQUIRE_DISPLAY();
  MainWindow w(false);
  w.resize(1200, 800);
  w.show();
  w.param_panel()->set_params(bad_params());
  w.open_log(QString::fromStdString(dir_ + "/garage.log"));  // loads garage.truth.json
  QString error;
  ASSERT_TRUE(wait_for_frame(w, 0, 20000, &error)) << error.toStdString();
  ASSERT_TRUE(w.tune_action()->isEnabled());
  w.tune_action()->trigger();
  TuneDialog* d = w.tune_dialog();
  ASSERT_NE(d, nullptr);
  EXPECT_TRUE(d->isVisible());
  EXPECT_EQ(d->request().budget, 200);  // the defaults of the issue
  EXPECT_DOUBLE_EQ(d->request().precision_floor, 0.97);
  EXPECT_EQ(d->request().set, TuneSet::kDetection);
  EXPECT_FALSE(d->apply_button()->isEnabled());
  TuneRequest r = d->request();
  r.budget = 10;
  d->set_request(r);
  d->start_button()->click();
  EXPECT_FALSE(d->start_button()->isEnabled());
  EXPECT_TRUE(d->cancel_button()->isEnabled());
  // Progress while it runs, the window's event loop serving it (the search is not on it).
  QTRY_VERIFY_WITH_TIMEOUT(d->progress_bar()->value() >= 1, 60000);
  EXPECT_EQ(d->progress_bar()->maximum(), 10);
  EXPECT_TRUE(d->best_label()->text().startsWith("Best objective"))
      << d->best_label()->text().toStdString();
  ASSERT_TRUE(wait_done(*d->session(), 120000));
  EXPECT_EQ(d->progress_bar()->value(), 10);
  EXPECT_EQ(d->plot()->trials(), 10);
  EXPECT_DOUBLE_EQ(d->plot()->best(), d->session()->outcome()->best_score().objective);
  // The plot draws the trials and the best so far (what a headless grab of the dialog shows).
  const QImage shot = grab_widget(*d);
  EXPECT_TRUE(shot.save(QString::fromStdString(dir_ + "/tune_dialog.png")));
  const QImage plot = grab_widget(*d->plot());
  EXPECT_GT(test::count_color(plot, palette::hypothesis_stage1()), 20);
  EXPECT_GT(test::count_color(plot, palette::accepted_box()), 20);
  EXPECT_TRUE(d->result_label()->text().contains("Best (trial"))
      << d->result_label()->text().toStdString();
  EXPECT_TRUE(d->moved_list()->toPlainText().contains("gating.support_threshold  0.28 -> "))
      << d->moved_list()->toPlainText().toStdString();
  ASSERT_TRUE(d->apply_button()->isEnabled());
  EXPECT_FALSE(d->undo_button()->isEnabled());

  const double tuned = d->session()->outcome()->best_params.gating.support_threshold;
  QSignalSpy changed(w.param_panel(), &ParamPanel::params_changed);  // what re-runs the log
  d->apply_button()->click();
  EXPECT_EQ(changed.size(), 1);
  EXPECT_DOUBLE_EQ(w.param_panel()->params().gating.support_threshold, tuned);
  EXPECT_LT(tuned, 0.28);
  EXPECT_TRUE(w.undo_tune_action()->isEnabled());
  EXPECT_TRUE(d->undo_button()->isEnabled());
  w.undo_tune_action()->trigger();
  EXPECT_DOUBLE_EQ(w.param_panel()->params().gating.support_threshold, 0.28);
  EXPECT_EQ(changed.size(), 2);
  EXPECT_FALSE(w.undo_tune_action()->isEnabled());
  EXPECT_FALSE(d->undo_button()->isEnabled());
}

TEST_F(TuneInTheStudio, ClosingTheWindowStopsARunningTune) {
  PARKMAP_REQUIRE_DISPLAY();
  auto w = std::make_unique<MainWindow>(false);
  w->show();
  w->open_log(QString::fromStdString(dir_ + "/garage.log"));
  QString error;
  ASSERT_TRUE(wait_for_frame(*w, 0, 20000, &error)) << error.toStdString();
  TuneDialog* d = w->show_tune_dialog();
  d->start_button()->click();  // budget 200
  QTRY_VERIFY_WITH_TIMEOUT(d->session()->trials_done() >= 1, 60000);
  w->close();
  ASSERT_TRUE(wait_done(*d->session(), 30000));
  ASSERT_NE(d->session()->outcome(), nullptr);
  EXPECT_TRUE(d->session()->outcome()->stopped);
  EXPECT_LT(d->session()->outcome()->trials.size(), 200u);
  QElapsedTimer t;
  t.start();
  w.reset();
  EXPECT_LT(t.elapsed(), 5000);
}

// The search runs off the GUI thread: while it runs a 5 ms timer is served on time (the bound
// asserted is "not frozen", the latency is printed) and the window still plays the log.
TEST_F(TuneInTheStudio, TheWindowStaysResponsiveDuringATune) {
  PARKMAP_REQUIRE_DISPLAY();
  MainWindow w(false);
  w.show();
  w.open_log(QString::fromStdString(dir_ + "/garage.log"));
  QString error;
  ASSERT_TRUE(wait_for_frame(w, 0, 20000, &error)) << error.toStdString();
  TuneDialog* d = w.show_tune_dialog();
  d->start_button()->click();  // budget 200
  QTRY_VERIFY_WITH_TIMEOUT(d->session()->trials_done() >= 1, 60000);
  int frames = 0;
  QObject::connect(&w, &MainWindow::frame_shown, &w, [&](int) { ++frames; });
  w.play();
  const int trials_before = d->session()->trials_done();
  QElapsedTimer clock;
  clock.start();
  double last = 0.0, worst = 0.0;
  while (clock.elapsed() < 1500 && d->session()->running()) {
    QTest::qWait(5);
    const double now = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
    worst = std::max(worst, now - last - 5.0);
    last = now;
  }
  const int trials = d->session()->trials_done() - trials_before;
  w.pause();
  d->cancel_button()->click();
  std::cout << "during a tune: the event loop at most " << worst << " ms late, " << frames
            << " frames drawn and " << trials << " trials in " << clock.elapsed() << " ms\n";
  EXPECT_LT(worst, 500.0);
  EXPECT_GT(frames, 5);
  EXPECT_GT(trials, 0);
  ASSERT_TRUE(wait_done(*d->session(), 30000));
}

TEST_F(TuneInTheStudio, ClosingTheDialogCancelsItsSearch) {
  PARKMAP_REQUIRE_DISPLAY();
  MainWindow w(false);
  w.show();
  w.open_log(QString::fromStdString(dir_ + "/garage.log"));
  QString error;
  ASSERT_TRUE(wait_for_frame(w, 0, 20000, &error)) << error.toStdString();
  TuneDialog* d = w.show_tune_dialog();
  d->start_button()->click();  // budget 200
  QTRY_VERIFY_WITH_TIMEOUT(d->session()->trials_done() >= 2, 60000);
  d->close();
  EXPECT_FALSE(d->isVisible());
  ASSERT_TRUE(wait_done(*d->session(), 30000));
  ASSERT_NE(d->session()->outcome(), nullptr);
  EXPECT_TRUE(d->session()->outcome()->stopped);
  // Reopened, it shows the result kept and can apply it.
  EXPECT_EQ(w.show_tune_dialog(), d);
  EXPECT_TRUE(d->result_label()->text().startsWith("Cancelled after"))
      << d->result_label()->text().toStdString();
  EXPECT_TRUE(d->start_button()->isEnabled());
  EXPECT_FALSE(d->cancel_button()->isEnabled());
}

}  // namespace
}  // namespace parkmap::studio
