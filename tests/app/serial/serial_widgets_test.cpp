#include <gtest/gtest.h>

#include <QComboBox>
#include <QSignalSpy>
#include <QToolButton>

#include "app/studio/connect_dialog.h"
#include "app/studio/live_indicator.h"
#include "tests/app/serial/serial_test_helpers.h"

namespace parkmap::studio {
namespace {

TEST(ConnectDialog, SettingsRoundTripAndTypedPtyPath) {
  test::serial_app();
  ConnectDialog d;
  SerialSettings s;
  s.port = "/dev/pts/7";
  s.baud = 500000;
  s.variant = {100, 25};
  s.units_mm = true;
  s.odometry_udp_port = 5600;
  d.set_settings(s);
  const SerialSettings got = d.settings();
  EXPECT_EQ(got.port, "/dev/pts/7");
  EXPECT_EQ(got.baud, 500000);
  EXPECT_EQ(got.variant, (lms::LmsVariant{100, 25}));
  EXPECT_TRUE(got.units_mm);
  EXPECT_EQ(got.odometry_udp_port, 5600);
  const auto o = got.lms_options();
  EXPECT_EQ(o.baud, 500000);
  EXPECT_EQ(o.resolution_cdeg, 25);
  // Listed ports carry their system location as data.
  for (int i = 0; i < d.port_box()->count(); ++i) {
    EXPECT_TRUE(d.port_box()->itemData(i).toString().startsWith("/dev/"));
  }
}

TEST(LiveIndicator, ShowsTheStatsAndTogglesRecording) {
  test::serial_app();
  LiveIndicator w;
  LiveStats s;
  s.state = lms::LmsState::kStreaming;
  s.frames_per_s = 37.4;
  s.crc_errors = 3;
  s.reconnects = 1;
  w.set_stats(s);
  EXPECT_EQ(w.text(), "streaming  37 fr/s  CRC 3  reconnects 1");
  QSignalSpy spy(&w, &LiveIndicator::record_toggled);
  w.record_button()->click();
  ASSERT_EQ(spy.count(), 1);
  EXPECT_TRUE(spy.at(0).at(0).toBool());
  s.recording = true;
  s.recorded_telegrams = 120;
  w.set_stats(s);
  EXPECT_TRUE(w.text().endsWith("REC 120"));
  EXPECT_EQ(spy.count(), 1);  // set_stats does not re-emit
  EXPECT_NE(LiveIndicator::state_color(lms::LmsState::kStreaming),
            LiveIndicator::state_color(lms::LmsState::kFailed));
  w.resize(400, 30);
  const QImage img = w.grab().toImage();
  // The green dot is drawn at the left.
  EXPECT_EQ(img.pixelColor(10, 15), LiveIndicator::state_color(lms::LmsState::kStreaming));
}

}  // namespace
}  // namespace parkmap::studio
