// Replaying at full speed keeps the window responsive (issue 5): while the worker plays a log
// as fast as possible, a 5 ms UI timer measures how late the event loop serves it, and the
// window keeps drawing new frames. The latency is reported (test property and stdout); the
// only bound asserted is "not frozen" (a second), not a speed claim.
#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <algorithm>
#include <iostream>
#include <vector>

#include "app/studio/main_window.h"
#include "app/studio/pipeline_worker.h"
#include "app/studio/screenshot.h"
#include "tests/app/studio/studio_test_helpers.h"
#include "tests/widgets/gui_test_env.h"
#include "widgets/playback_bar.h"

namespace parkmap::studio {
namespace {

TEST(Responsiveness, EventLoopStaysLiveWhilePlayingAsFastAsPossible) {
  PARKMAP_REQUIRE_DISPLAY();
  const std::string log = test::temp_dir("responsiveness") + "/room.log";
  test::write_room_log(log, 4000);
  MainWindow w(/*persist_settings=*/false);
  w.resize(1200, 800);
  w.show();
  w.open_log(QString::fromStdString(log));
  QString error;
  ASSERT_TRUE(wait_for_frame(w, 0, 30000, &error)) << error.toStdString();

  int frames = 0;
  QObject::connect(&w, &MainWindow::frame_shown, &w, [&](int) { ++frames; });
  w.playback_bar()->set_speed_index(static_cast<int>(PlaybackBar::kSpeeds.size()) - 1);
  w.playback_bar()->set_loop(true);  // keeps playing however fast the machine is
  w.play();
  // Warm-up: the first frames compile the layers' shaders (slow under llvmpipe).
  {
    QEventLoop warm;
    QTimer::singleShot(1000, &warm, &QEventLoop::quit);
    warm.exec();
  }
  frames = 0;

  constexpr int kPeriodMs = 5;
  std::vector<double> late_ms;
  QElapsedTimer clock;
  clock.start();
  double last = 0.0;
  QTimer probe;
  probe.setTimerType(Qt::PreciseTimer);
  probe.setInterval(kPeriodMs);
  QEventLoop loop;
  QObject::connect(&probe, &QTimer::timeout, &loop, [&] {
    const double now = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
    late_ms.push_back(std::max(0.0, now - last - kPeriodMs));
    last = now;
    if (now > 2000.0) loop.quit();
  });
  last = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
  probe.start();
  loop.exec();
  const int index = w.shown_frame()->index;
  const int scans_played = w.worker()->scans_stepped();
  w.pause();

  ASSERT_GT(late_ms.size(), 10u);
  std::sort(late_ms.begin(), late_ms.end());
  const double median = late_ms[late_ms.size() / 2];
  const double p99 = late_ms[late_ms.size() * 99 / 100];
  const double worst = late_ms.back();
  std::cout << "event-loop latency while playing as fast as possible: median " << median
            << " ms, p99 " << p99 << " ms, max " << worst << " ms; " << frames
            << " frames drawn in 2 s; the worker stepped " << scans_played << " scans\n";
  ::testing::Test::RecordProperty("latency_median_ms", std::to_string(median));
  ::testing::Test::RecordProperty("latency_p99_ms", std::to_string(p99));
  ::testing::Test::RecordProperty("latency_max_ms", std::to_string(worst));
  EXPECT_LT(worst, 1000.0) << "the UI thread was blocked";
  // Liveness, not a frame rate (that is the studio bench's): a window that stopped drawing
  // shows at most one frame in 2 s; on the 2 shared cores with the other tests running, 7-30.
  EXPECT_GE(frames, 4) << "the window stopped drawing while the worker played";
  EXPECT_GT(scans_played, 100) << "the worker did not play";
  EXPECT_GE(index, 0);
}

}  // namespace
}  // namespace parkmap::studio
