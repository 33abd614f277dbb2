// File > Open reference map under Xvfb (issue 20 item 4): a first visit of the simulated garage
// mapped by the real `parkmap run`, then its revisit (half the cars churned) played in the
// studio against that map: at the last scan (the refined map and its grid) the statistics
// panel counts the changes and bays as `parkmap diff` / `parkmap bays` do, and the changes and
// bays layers are listed and drawn. Without a reference map those layers are not listed.
#include <gtest/gtest.h>

#include <vtkPolyData.h>
#include <QSignalSpy>

#include "app/studio/main_window.h"
#include "app/studio/pipeline_worker.h"
#include "app/studio/reference_map.h"
#include "app/studio/screenshot.h"
#include "tests/app/studio/parkmap_cli.h"
#include "tests/app/studio/studio_test_helpers.h"
#include "tests/test_paths.h"
#include "tests/widgets/gui_test_env.h"
#include "widgets/scene_view.h"
#include "widgets/stats_view.h"

namespace parkmap::studio {
namespace {

void parkmap_cli(const QStringList& args) { test::run_parkmap_cli(args, 120000); }

using test::wait_until;

TEST(MainWindowReference, ARevisitPlayedAgainstTheFirstVisitsMapCountsItsChanges) {
  PARKMAP_REQUIRE_DISPLAY();
  const QString dir = QString::fromStdString(test::temp_dir("main_window_reference"));
  parkmap_cli({"simulate", "--preset", "garage", "--seed", "1", "--scans", "300", "--out",
               dir + "/v1.log", "--truth", dir + "/v1.truth.json"});
  parkmap_cli({"run", dir + "/v1.log", "--out", dir + "/v1"});
  parkmap_cli({"simulate", "--preset", "garage", "--seed", "2", "--scans", "300", "--revisit-of",
               dir + "/v1.truth.json", "--churn", "0.5", "--out", dir + "/v2.log", "--truth",
               dir + "/v2.truth.json"});

  MainWindow w(false);
  w.resize(1200, 800);
  w.show();
  w.open_log(dir + "/v2.log");
  QString error;
  ASSERT_TRUE(wait_for_frame(w, 0, 20000, &error)) << error.toStdString();
  SceneView* scene = w.scene_view();
  EXPECT_FALSE(scene->layer_applicable(LayerId::kChanges));
  EXPECT_FALSE(scene->layer_applicable(LayerId::kBays));
  EXPECT_FALSE(w.open_reference_map(dir + "/missing/map.json"));  // a warning, nothing opened
  EXPECT_FALSE(scene->layer_applicable(LayerId::kChanges));

  ASSERT_TRUE(w.open_reference_map(dir + "/v1/map.json"));
  EXPECT_TRUE(scene->layer_drawn(LayerId::kChanges));
  EXPECT_TRUE(scene->layer_drawn(LayerId::kBays));
  EXPECT_TRUE(w.stats_view()->value("Reference map").startsWith("v1/map.json"));

  // Mid-log: the merged map so far, no grid yet (the CLI's rule: A's vehicles without a match
  // are unobserved), and the panel says so.
  w.seek(250);
  ASSERT_TRUE(wait_for_frame(w, 250, 60000, &error)) << error.toStdString();
  const auto compared_shown = [&] {
    return w.reference_comparison() &&
           w.reference_comparison()->map_b == w.shown_frame()->pipeline->map.get();
  };
  ASSERT_TRUE(wait_until(compared_shown, 30.0));
  ASSERT_FALSE(w.shown_frame()->pipeline->map->vehicles.empty());
  EXPECT_FALSE(w.reference_comparison()->grid_b);
  EXPECT_EQ(w.reference_comparison()->count(Change::kLeft), 0);
  EXPECT_TRUE(w.stats_view()->value("Reference map").contains("once the current map has a grid"))
      << w.stats_view()->value("Reference map").toStdString();

  w.seek(299);  // the refined map and its grid
  ASSERT_TRUE(wait_for_frame(w, 299, 60000, &error)) << error.toStdString();
  ASSERT_TRUE(w.shown_frame()->pipeline && w.shown_frame()->pipeline->grid);
  ASSERT_TRUE(wait_until(compared_shown, 30.0));
  EXPECT_TRUE(w.reference_comparison()->grid_b);
  const auto c = w.reference_comparison();
  ASSERT_TRUE(c->diff) << c->diff_error;
  ASSERT_TRUE(c->bays) << c->bays_error;

  // The same comparison as the CLI's on the same maps (the studio's map is the run's map).
  const ReferenceMap ref = ReferenceMap::load((dir + "/v1/map.json").toStdString());
  const ReferenceComparison expected =
      ref.compare(*w.shown_frame()->pipeline->map, w.shown_frame()->pipeline->grid.get());
  EXPECT_EQ(c->changes, expected.changes);
  int total = 0;
  for (int n : c->changes) total += n;
  EXPECT_EQ(total, static_cast<int>(c->diff->changes.size()));
  EXPECT_GT(c->count(Change::kUnchanged), 0);
  EXPECT_GT(c->count(Change::kUnchanged) + c->count(Change::kLeft) + c->count(Change::kArrived) +
                c->count(Change::kMoved),
            c->count(Change::kUnchanged));  // something changed and was seen
  EXPECT_GT(c->bays_occupied, 0);
  EXPECT_GT(c->bays_free, 0);

  const QString changes = w.stats_view()->value("Changes");
  EXPECT_EQ(changes, QStringLiteral("unchanged %1  moved %2  left %3  arrived %4  unobserved %5")
                         .arg(c->count(Change::kUnchanged))
                         .arg(c->count(Change::kMoved))
                         .arg(c->count(Change::kLeft))
                         .arg(c->count(Change::kArrived))
                         .arg(c->count(Change::kUnobserved)));
  EXPECT_EQ(w.stats_view()->value("Bays"), QStringLiteral("free %1  occupied %2  unknown %3")
                                               .arg(c->bays_free)
                                               .arg(c->bays_occupied)
                                               .arg(c->bays_unknown));
  EXPECT_GT(scene->layer(LayerId::kChanges).data()->GetNumberOfLines(), 0);
  EXPECT_GT(scene->layer(LayerId::kBays).data()->GetNumberOfLines(), 0);

  // The first visit itself against its own map: a new log drops the last comparison, and at
  // its last scan every vehicle is unchanged (the studio maps it as `parkmap run` did).
  w.open_log(dir + "/v1.log");
  ASSERT_TRUE(wait_for_frame(w, 0, 20000, &error)) << error.toStdString();
  if (!w.shown_frame()->pipeline || !w.shown_frame()->pipeline->map) {
    EXPECT_EQ(w.reference_comparison(), nullptr);
    EXPECT_EQ(w.stats_view()->value("Changes"), QStringLiteral("-"));
  }
  w.seek(299);
  ASSERT_TRUE(wait_for_frame(w, 299, 60000, &error)) << error.toStdString();
  ASSERT_TRUE(wait_until(compared_shown, 30.0));
  const auto same = w.reference_comparison();
  ASSERT_TRUE(same->diff) << same->diff_error;
  EXPECT_EQ(same->count(Change::kUnchanged), static_cast<int>(ref.map().vehicles.size()));
  EXPECT_EQ(same->count(Change::kLeft) + same->count(Change::kArrived) +
                same->count(Change::kMoved) + same->count(Change::kUnobserved),
            0);
}

}  // namespace
}  // namespace parkmap::studio
