// The studio window live with parkmap-lms-sim (the executable) on a pseudo-terminal, through the
// window's own Live session (what Live > Connect... and --port use): the scans stream into the
// scene, the live indicator in the status bar says "streaming", and Record writes a native log
// that the window then replays with the scans it showed live.
#include <gtest/gtest.h>

#include <QAction>
#include <QMenuBar>
#include <QProcess>
#include <QStatusBar>
#include <filesystem>

#include "app/studio/live_indicator.h"
#include "app/studio/main_window.h"
#include "app/studio/screenshot.h"
#include "app/studio/serial_live_session.h"
#include "core/io/native_log_reader.h"
#include "tests/app/studio/studio_test_helpers.h"
#include "tests/test_paths.h"
#include "tests/widgets/gui_test_env.h"
#include "widgets/palette.h"
#include "widgets/scene/scan_layers.h"
#include "widgets/scene_view.h"

namespace parkmap::studio {
namespace {

// Runs the event loop until `pred` holds or `timeout_s` passes; returns pred().
using test::wait_until;

// parkmap-lms-sim as a child process; its "pty: /dev/pts/N" line names the port.
class LmsSimProcess {
 public:
  explicit LmsSimProcess(const QStringList& args) {
    const QString exe = QString::fromStdString(test::binary_dir() + "/app/lms_sim/parkmap-lms-sim");
    if (!std::filesystem::exists(exe.toStdString())) {
      error_ = "not built: " + exe;
      return;
    }
    process_.setProcessChannelMode(QProcess::SeparateChannels);
    process_.start(exe, args);
    QByteArray out;
    wait_until(
        [&] {
          out += process_.readAllStandardOutput();
          return out.contains("scans: ") && out.endsWith('\n');
        },
        20.0);
    const int at = out.indexOf("pty: ");
    if (at < 0) {
      error_ = "no pty line from parkmap-lms-sim: " + QString::fromUtf8(out);
      return;
    }
    port_ = QString::fromUtf8(out.mid(at + 5, out.indexOf('\n', at) - at - 5));
  }
  ~LmsSimProcess() {
    process_.terminate();
    if (!process_.waitForFinished(3000)) process_.kill();
    process_.waitForFinished(3000);
  }
  const QString& port() const { return port_; }
  const QString& error() const { return error_; }

 private:
  QProcess process_;
  QString port_;
  QString error_;
};

// Fraction of the frame's valid scan points (inside the view) drawn in something other than the
// background, and the same at the points half-way between the scanner and them.
std::pair<double, double> scan_drawn_fraction(MainWindow& w, const StudioFrame& frame) {
  const QImage img = grab_widget(*w.scene_view()).convertToFormat(QImage::Format_RGB32);
  const auto drawn_near = [&](const QPointF& px) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const QColor c =
            img.pixelColor(static_cast<int>(px.x()) + dx, static_cast<int>(px.y()) + dy);
        if (test::color_distance(c, palette::background()) > 60.0) return true;
      }
    }
    return false;
  };
  const QRectF inner = QRectF(img.rect()).adjusted(3, 3, -4, -4);
  int inside = 0, hits = 0, half_inside = 0, half_hits = 0;
  const Eigen::Vector2d centre = frame.sensor_world.translation();
  for (const auto& p : scan_points_world(frame.record->scan, frame.sensor_world)) {
    const QPointF px = w.scene_view()->widget_pos_of(p);
    if (inner.contains(px)) {
      ++inside;
      hits += drawn_near(px) ? 1 : 0;
    }
    const QPointF hx = w.scene_view()->widget_pos_of(0.5 * (centre + p));
    if (inner.contains(hx)) {
      ++half_inside;
      half_hits += drawn_near(hx) ? 1 : 0;
    }
  }
  if (inside < 30 || half_inside < 30) return {0.0, 1.0};
  return {static_cast<double>(hits) / inside, static_cast<double>(half_hits) / half_inside};
}

bool same_beams(const LaserScan& a, const LaserScan& b) {
  if (a.size() != b.size()) return false;
  for (int i = 0; i < a.size(); ++i) {
    if (a.is_valid(i) != b.is_valid(i)) return false;
    if (a.is_valid(i) &&
        std::abs(a.ranges_m[static_cast<size_t>(i)] - b.ranges_m[static_cast<size_t>(i)]) > 1e-3) {
      return false;
    }
  }
  return true;
}

TEST(StudioLiveWindow, StreamsFromTheSimulatedScannerAndRecordsAReplayableLog) {
  PARKMAP_REQUIRE_DISPLAY();
  const std::string dir = test::temp_dir("studio_live_window");
  LmsSimProcess sim({"--variant", "180x0.5", "--preset", "garage", "--scans", "3000"});
  ASSERT_TRUE(sim.error().isEmpty()) << sim.error().toStdString();

  MainWindow window(/*persist_settings=*/false);
  window.resize(1200, 800);
  window.show();
  // The Live menu carries the session's Connect action.
  QMenu* live_menu = nullptr;
  for (QAction* a : window.menuBar()->actions()) {
    if (a->text() == "&Live") live_menu = a->menu();
  }
  ASSERT_NE(live_menu, nullptr);
  bool has_connect = false;
  for (QAction* a : live_menu->actions()) has_connect |= a->text().startsWith("&Connect");
  EXPECT_TRUE(has_connect);

  SerialSettings s;
  s.port = sim.port();
  s.baud = 500000;
  s.variant = {180, 50};
  window.connect_live(s);  // laser-only: no odometry port
  ASSERT_TRUE(wait_until(
      [&] {
        const auto f = window.shown_frame();
        return f && f->scan_count >= 15;
      },
      30.0))
      << "no live scans";
  SerialLiveSession* live = window.live_session();
  ASSERT_NE(live, nullptr);
  ASSERT_NE(live->indicator(), nullptr);
  EXPECT_TRUE(live->indicator()->isVisible());
  EXPECT_TRUE(wait_until([&] { return live->indicator()->text().startsWith("streaming"); }, 5.0))
      << live->indicator()->text().toStdString();
  EXPECT_TRUE(window.statusBar()->isAncestorOf(live->indicator()));

  // Record while the scans keep coming; remember every scan shown meanwhile.
  const QString rec = QString::fromStdString(dir + "/live.lms");
  std::vector<std::shared_ptr<const ScanRecord>> shown;
  const auto c = QObject::connect(&window, &MainWindow::frame_shown, [&](int) {
    if (const auto f = window.shown_frame(); f && f->record) shown.push_back(f->record);
  });
  ASSERT_TRUE(live->set_recording(true, rec));
  ASSERT_TRUE(wait_until([&] { return live->stats().recorded_telegrams >= 120; }, 30.0));
  ASSERT_TRUE(live->set_recording(false));
  QObject::disconnect(c);
  EXPECT_FALSE(live->stats().recording);

  // The live view: only the scan layer, drawn where the streamed scan's points project.
  window.pause();
  wait_until([] { return false; }, 0.3);
  window.redraw_if_newer();
  window.apply_layers({LayerId::kScan});
  window.fit_to_frame();
  const auto frame = window.shown_frame();
  ASSERT_TRUE(frame && frame->record);
  const auto [at_points, half_way] = scan_drawn_fraction(window, *frame);
  EXPECT_GT(at_points, 0.9);
  EXPECT_LT(half_way, 0.3);
  live->disconnect_scanner();

  // The recording replays: its scans are scans the window showed live, in order.
  NativeLogReader replay(rec.toStdString());
  std::vector<LaserScan> replayed;
  while (auto r = replay.next()) replayed.push_back(r->scan);
  EXPECT_EQ(replay.stats().skipped, 0);
  ASSERT_GE(replayed.size(), 30u);
  // Every scan the window showed while recording (away from the ends of the recording) is in
  // the recording; the window draws at display rate, so it skips some of the recorded ones.
  // Scans are matched by their beams (the simulated robot moves, so each scan differs).
  const double t_first = replayed.front().t_s + 0.1, t_last = replayed.back().t_s - 0.1;
  int shown_in_span = 0, matched = 0;
  double max_dt = 0.0;
  for (const auto& s_rec : shown) {
    if (s_rec->scan.t_s < t_first || s_rec->scan.t_s > t_last) continue;
    ++shown_in_span;
    for (const auto& r : replayed) {
      if (same_beams(s_rec->scan, r)) {
        ++matched;
        max_dt = std::max(max_dt, std::abs(s_rec->scan.t_s - r.t_s));
        break;
      }
    }
  }
  EXPECT_GE(shown_in_span, 3) << "shown " << shown.size() << ", recorded " << replayed.size();
  EXPECT_EQ(matched, shown_in_span);
  EXPECT_LT(max_dt, 0.05);  // the recorded receive times are the live scans' times

  // ... and opens in the window as a log of the same number of scans.
  window.open_log(rec);
  const int n = static_cast<int>(replayed.size());
  EXPECT_TRUE(wait_until(
      [&] {
        const auto f = window.shown_frame();
        return f && f->index == 0 && f->scan_count == n;
      },
      20.0))
      << "scan " << window.shown_frame()->index << " of " << window.shown_frame()->scan_count;
  EXPECT_TRUE(same_beams(window.shown_frame()->record->scan, replayed.front()));
}

}  // namespace
}  // namespace parkmap::studio
