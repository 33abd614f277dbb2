// A revisit localised live in the reference map under Xvfb (issue 20 item 4): a first visit of
// the simulated garage mapped by the real `parkmap run`, its revisit (churn 0.3) simulated with
// an odometry that turns 0.004 rad too much per metre (13 times the default). Played in the studio
// against the first map: mid-log the tracking's run->reference transform puts the drifting run back
// on its truth, and at the last scan the changes are those of `parkmap diff A/map.json B/map.json`
// with B = `parkmap run LOG2 --map A/map.json`. (Without --map the refined map of this revisit
// now comes out in the same place too: the long links hold its path; the live map does not.)
#include <gtest/gtest.h>

#include <QFile>
#include <QRegularExpression>
#include <array>
#include <cmath>
#include <cstdio>

#include "app/studio/main_window.h"
#include "app/studio/reference_map.h"
#include "app/studio/screenshot.h"
#include "core/mapping/moved_map.h"
#include "core/sim/truth.h"
#include "tests/app/studio/parkmap_cli.h"
#include "tests/app/studio/studio_test_helpers.h"
#include "tests/test_paths.h"
#include "tests/widgets/gui_test_env.h"
#include "widgets/stats_view.h"

namespace parkmap::studio {
namespace {

using test::run_parkmap_cli;

// `parkmap diff`'s summary line, in Change order (unchanged moved left arrived unobserved).
std::array<int, kChangeKinds> diff_counts(const QString& out) {
  std::array<int, kChangeKinds> n{};
  const char* names[] = {"unchanged", "moved", "left", "arrived", "unobserved"};
  for (int k = 0; k < kChangeKinds; ++k) {
    const auto m = QRegularExpression(QStringLiteral("%1=(\\d+)").arg(names[k])).match(out);
    EXPECT_TRUE(m.hasMatch()) << out.toStdString();
    n[static_cast<size_t>(k)] = m.captured(1).toInt();
  }
  return n;
}

Change change_of(int k) { return static_cast<Change>(k); }

using test::wait_until;

TEST(MainWindowLocalise, ADriftingRevisitIsComparedInTheReferenceFrame) {
  PARKMAP_REQUIRE_DISPLAY();
  const QString dir = QString::fromStdString(test::temp_dir("main_window_localise"));
  const QString scans = QStringLiteral("1500");
  run_parkmap_cli({"simulate", "--preset", "garage", "--seed", "1", "--scans", scans, "--out",
                   dir + "/v1.log", "--truth", dir + "/v1.truth.json"});
  run_parkmap_cli({"run", dir + "/v1.log", "--out", dir + "/v1"});
  {
    QFile f(dir + "/drift.json");
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(R"({"odom_yaw_bias_rad_per_m": 0.008})");
  }
  run_parkmap_cli({"simulate", "--preset", "garage", "--seed", "2", "--scans", scans,
                   "--sim-options", dir + "/drift.json", "--revisit-of", dir + "/v1.truth.json",
                   "--churn", "0.3", "--out", dir + "/v2.log", "--truth", dir + "/v2.truth.json"});
  run_parkmap_cli({"run", dir + "/v2.log", "--map", dir + "/v1/map.json", "--out", dir + "/v2"});
  const auto localised = diff_counts(
      run_parkmap_cli({"diff", dir + "/v1/map.json", dir + "/v2/map.json", "--out", dir + "/d"}));
  const Truth truth = load_truth_file((dir + "/v2.truth.json").toStdString());

  MainWindow w(false);
  w.resize(1200, 800);
  w.show();
  w.open_log(dir + "/v2.log");
  QString error;
  ASSERT_TRUE(wait_for_frame(w, 0, 20000, &error)) << error.toStdString();
  ASSERT_TRUE(w.open_reference_map(dir + "/v1/map.json"));
  const auto compared_shown = [&] {
    return w.reference_comparison() &&
           w.reference_comparison()->map_b == w.shown_frame()->pipeline->map.get();
  };

  // Late in the log: the run's own pose has drifted off the truth; the tracking has not, and the
  // live map was compared moved by its transform.
  const int late = 1200;
  w.seek(late);
  ASSERT_TRUE(wait_for_frame(w, late, 60000, &error)) << error.toStdString();
  ASSERT_TRUE(wait_until(compared_shown, 30.0));
  const Frame& f = *w.shown_frame()->pipeline;
  ASSERT_TRUE(f.saved_tracking.has_value());
  const MapTracking& t = *f.saved_tracking;
  const Pose2& at = truth.trajectory[static_cast<size_t>(late)].pose;
  const double run_error = (f.mean_pose.translation() - at.translation()).norm();
  const double tracked_error =
      ((t.run_to_saved * f.mean_pose).translation() - at.translation()).norm();
  std::printf("scan %d: run %.3f m off the truth, tracked %.3f m; %d/%d used, %.2f ms a step\n",
              late, run_error, tracked_error, t.used, t.steps, t.step_ms);
  EXPECT_GT(run_error, 0.4);
  EXPECT_LT(tracked_error, 0.25);
  EXPECT_LT(tracked_error, run_error / 3.0);
  const auto mid = w.reference_comparison();
  ASSERT_TRUE(mid->diff) << mid->diff_error;
  ASSERT_TRUE(mid->moved_by.has_value());
  EXPECT_GT(std::hypot(mid->moved_by->x, mid->moved_by->y), 0.25);
  EXPECT_TRUE(w.stats_view()
                  ->value("Localised")
                  .startsWith(QStringLiteral("%1/%2, score").arg(t.used).arg(t.steps)))
      << w.stats_view()->value("Localised").toStdString();
  const ReferenceMap ref = ReferenceMap::load((dir + "/v1/map.json").toStdString());
  // The live map was compared moved, each vehicle by the transform of its time: B's poses in
  // the diff are those.
  ASSERT_GE(f.saved_transforms.size(), static_cast<size_t>(t.steps));
  EXPECT_EQ(f.saved_transforms.back().pose.x, t.run_to_saved.x);
  const VehicleMap along = moved_map_along(*f.map, f.saved_transforms.to_trajectory());
  int checked = 0;
  for (const MapChange& ch : mid->diff->changes) {
    for (size_t i = 0; i < along.vehicles.size(); ++i) {
      if (ch.id_b != along.vehicles[i].id) continue;
      EXPECT_NEAR(ch.pose.x, along.vehicles[i].pose.x, 1e-9);
      EXPECT_NEAR(ch.pose.y, along.vehicles[i].pose.y, 1e-9);
      ++checked;
    }
  }
  EXPECT_GT(checked, 3);

  // The last scan: the refined map, localised in the reference as `parkmap run --map` does.
  const int last = scans.toInt() - 1;
  w.seek(last);
  ASSERT_TRUE(wait_for_frame(w, last, 60000, &error)) << error.toStdString();
  ASSERT_TRUE(w.shown_frame()->pipeline && w.shown_frame()->pipeline->grid);
  ASSERT_TRUE(wait_until(compared_shown, 30.0));
  const auto c = w.reference_comparison();
  ASSERT_TRUE(c->diff) << c->diff_error;
  EXPECT_FALSE(c->moved_by.has_value());
  // The studio's refined map is the CLI's, vehicle for vehicle ...
  const ReferenceMap cli_b = ReferenceMap::load((dir + "/v2/map.json").toStdString());
  const VehicleMap& studio_b = *w.shown_frame()->pipeline->map;
  ASSERT_EQ(studio_b.vehicles.size(), cli_b.map().vehicles.size());
  for (size_t i = 0; i < studio_b.vehicles.size(); ++i) {
    EXPECT_EQ(studio_b.vehicles[i].id, cli_b.map().vehicles[i].id);
    EXPECT_NEAR(studio_b.vehicles[i].pose.x, cli_b.map().vehicles[i].pose.x, 1e-6);
    EXPECT_NEAR(studio_b.vehicles[i].pose.y, cli_b.map().vehicles[i].pose.y, 1e-6);
  }
  // ... so with the CLI's grid (grid.png read back) the counts are `parkmap diff`'s exactly;
  // the studio builds its own grid from the update steps' surfaces (the log is in memory),
  // `parkmap run` from every scan read again, which can turn a footprint near the threshold
  // from unobserved to left or back: within 1 of each.
  const ReferenceComparison with_cli_grid = ref.compare(studio_b, cli_b.grid());
  int total = 0, cli_total = 0;
  for (int k = 0; k < kChangeKinds; ++k) {
    const size_t i = static_cast<size_t>(k);
    EXPECT_EQ(with_cli_grid.count(change_of(k)), localised[i]) << "change " << k;
    EXPECT_NEAR(c->count(change_of(k)), localised[i], 1) << "change " << k;
    total += c->count(change_of(k));
    cli_total += localised[i];
  }
  EXPECT_EQ(total, cli_total);
  std::printf("studio: unchanged=%d moved=%d left=%d arrived=%d unobserved=%d\n",
              c->count(change_of(0)), c->count(change_of(1)), c->count(change_of(2)),
              c->count(change_of(3)), c->count(change_of(4)));
}

}  // namespace
}  // namespace parkmap::studio
