// End to end over a pseudo-terminal: parkmap-lms-sim's server <-> the studio's QSerialPort
// live source, with the full handshake (9600 -> target baud).
#include <gtest/gtest.h>

#include <QSignalSpy>

#include "app/studio/serial_live_source.h"
#include "app/studio/serial_port_transport.h"
#include "core/io/native_log_reader.h"
#include "tests/app/serial/serial_test_helpers.h"

namespace parkmap::studio {
namespace {

using test::SimThread;

struct Received {
  std::vector<ScanRecord> records;
  std::vector<std::pair<int, QString>> errors;
  std::vector<QString> log;
};

void collect(SerialLiveSource& src, Received& r) {
  QObject::connect(&src, &SerialLiveSource::scan_received,
                   [&r](const ScanRecord& rec) { r.records.push_back(rec); });
  QObject::connect(&src, &SerialLiveSource::error_occurred,
                   [&r](int k, const QString& m) { r.errors.emplace_back(k, m); });
  QObject::connect(&src, &SerialLiveSource::log_message,
                   [&r](const QString& m) { r.log.push_back(m); });
}

SerialSettings settings_for(const std::string& port, int baud, lms::LmsVariant v) {
  SerialSettings s;
  s.port = QString::fromStdString(port);
  s.baud = baud;
  s.variant = v;
  return s;
}

class SerialLiveSourceTest : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override { test::serial_app(); }
  test::TempDir tmp_;
};

TEST_P(SerialLiveSourceTest, ReceivedScansEqualTheLogs) {
  const int baud = GetParam();
  const lms::LmsVariant v{180, 50};
  const auto log = test::write_grid_log(tmp_.path("grid.log"), v, 12);
  lms_sim::LmsSimOptions so;
  so.variant = {180, 100};  // the handshake must change it
  SimThread sim(log, so);
  Received r;  // declared before the source, which may still report while it is destroyed
  SerialLiveSource src;
  collect(src, r);
  src.start(settings_for(sim.port(), baud, v));
  const size_t want = baud == 38400 ? 8 : 30;  // 38400 carries ~5 scans/s of 361 values
  ASSERT_TRUE(test::wait_for([&] { return r.records.size() >= want; }, 15.0))
      << "got " << r.records.size()
      << " scans; errors: " << (r.errors.empty() ? "none" : r.errors[0].second.toStdString());
  src.stop();
  // The device streams the log from its first scan, in order, looping.
  for (size_t i = 0; i < r.records.size(); ++i) {
    EXPECT_TRUE(test::same_beams(r.records[i].scan, log[i % log.size()])) << "scan " << i;
  }
  EXPECT_EQ(src.connection()->baud(), baud);
  EXPECT_EQ(src.stats().crc_errors, 0);
  EXPECT_TRUE(r.errors.empty());
  bool switched = false;
  for (const auto& m : r.log) switched |= m.contains(QString("switching to %1 baud").arg(baud));
  EXPECT_TRUE(switched);
  EXPECT_FALSE(r.records[0].odometry);  // laser-only: no odometry source
}

INSTANTIATE_TEST_SUITE_P(Bauds, SerialLiveSourceTest, ::testing::Values(38400, 500000));

class SerialFaultsTest : public ::testing::Test {
 protected:
  void SetUp() override { test::serial_app(); }
  test::TempDir tmp_;
};

TEST_F(SerialFaultsTest, OnePercentCorruptedFramesAreDroppedAndTheRestArrive) {
  const lms::LmsVariant v{180, 100};
  const auto log = test::write_grid_log(tmp_.path("grid.log"), v, 10);
  lms_sim::LmsSimOptions so;
  so.variant = v;
  so.corrupt_rate = 0.01;
  so.seed = 11;
  SimThread sim(log, so);
  Received r;  // declared before the source, which may still report while it is destroyed
  SerialLiveSource src;
  collect(src, r);
  src.start(settings_for(sim.port(), 500000, v));
  ASSERT_TRUE(test::wait_for([&] { return r.records.size() >= 400; }, 20.0)) << r.records.size();
  const auto before_stop = sim.stats();
  src.stop();
  // Every delivered scan is one of the log's: no corrupted frame got through.
  for (size_t i = 0; i < r.records.size(); ++i) {
    EXPECT_GE(test::find_in(log, r.records[i].scan), 0) << "scan " << i;
  }
  const auto& c = *src.connection();
  EXPECT_GT(before_stop.corrupted, 0);
  EXPECT_GE(c.stats().crc_errors, 1);
  // Frames sent while streaming vs frames received (the last one or two may be in flight).
  const double sent = static_cast<double>(before_stop.scans_sent);
  EXPECT_GE(static_cast<double>(r.records.size()), 0.98 * sent - 2) << "sent " << sent;
}

TEST_F(SerialFaultsTest, PowerLossIsFollowedByAReconnectAndTheStreamContinues) {
  const lms::LmsVariant v{180, 100};
  const auto log = test::write_grid_log(tmp_.path("grid.log"), v, 10);
  lms_sim::LmsSimOptions so;
  so.variant = v;
  so.disconnect_after_s = 1.0;
  so.offline_s = 1.0;
  SimThread sim(log, so);
  SerialSettings s = settings_for(sim.port(), 38400, v);
  s.advanced.silence_timeout_s = 0.3;
  s.advanced.reply_timeout_s = 0.1;
  Received r;  // declared before the source, which may still report while it is destroyed
  SerialLiveSource src;
  collect(src, r);
  src.start(s);
  ASSERT_TRUE(test::wait_for([&] { return src.stats().reconnects >= 1; }, 20.0));
  const size_t at_reconnect = r.records.size();
  ASSERT_TRUE(test::wait_for([&] { return r.records.size() >= at_reconnect + 10; }, 5.0));
  src.stop();
  EXPECT_GE(sim.stats().disconnects, 1);
  bool silence = false;
  for (const auto& [k, m] : r.errors) silence |= k == static_cast<int>(lms::LmsErrorKind::kSilence);
  EXPECT_TRUE(silence);
  for (size_t i = 0; i < r.records.size(); ++i) {
    EXPECT_GE(test::find_in(log, r.records[i].scan), 0) << "scan " << i;
  }
}

TEST_F(SerialFaultsTest, UnpluggedPortIsReopenedWhenItComesBack) {
  const lms::LmsVariant v{180, 100};
  const auto log = test::write_grid_log(tmp_.path("grid.log"), v, 10);
  lms_sim::LmsSimOptions so;
  so.variant = v;
  so.disconnect_after_s = 1.0;
  so.offline_s = 1.0;
  so.disconnect_mode = lms_sim::DisconnectMode::kUnplug;
  SimThread sim(log, so, tmp_.path("lms-link"));
  SerialSettings s = settings_for(sim.port(), 500000, v);
  s.advanced.silence_timeout_s = 0.3;
  s.advanced.reply_timeout_s = 0.1;
  Received r;  // declared before the source, which may still report while it is destroyed
  SerialLiveSource src;
  collect(src, r);
  src.start(s);
  ASSERT_TRUE(test::wait_for([&] { return src.stats().reconnects >= 1; }, 20.0));
  const size_t at_reconnect = r.records.size();
  ASSERT_TRUE(test::wait_for([&] { return r.records.size() >= at_reconnect + 10; }, 5.0));
  src.stop();
  bool port_gone = false;
  for (const auto& [k, m] : r.errors) {
    port_gone |= k == static_cast<int>(lms::LmsErrorKind::kNoSuchPort) ||
                 k == static_cast<int>(lms::LmsErrorKind::kPortIo) ||
                 k == static_cast<int>(lms::LmsErrorKind::kSilence);
  }
  EXPECT_TRUE(port_gone);
}

TEST_F(SerialFaultsTest, RecordingReplaysToIdenticalScans) {
  const lms::LmsVariant v{180, 50};
  const auto log = test::write_grid_log(tmp_.path("grid.log"), v, 9);
  lms_sim::LmsSimOptions so;
  so.interlaced = true;  // partial scans, assembled on both sides the same way
  SimThread sim(log, so);
  Received r;  // declared before the source, which may still report while it is destroyed
  SerialLiveSource src;
  collect(src, r);
  src.start(settings_for(sim.port(), 500000, v));
  QString error;
  ASSERT_TRUE(src.start_recording(QString::fromStdString(tmp_.path("rec.lms")), &error))
      << error.toStdString();
  ASSERT_TRUE(test::wait_for([&] { return r.records.size() >= 20; }, 15.0));
  src.stop();  // ends the recording too
  NativeLogReader replay(tmp_.path("rec.lms"));
  std::vector<LaserScan> replayed;
  while (auto rec = replay.next()) replayed.push_back(rec->scan);
  ASSERT_EQ(replayed.size(), r.records.size());
  for (size_t i = 0; i < replayed.size(); ++i) {
    EXPECT_TRUE(test::same_beams(replayed[i], r.records[i].scan)) << i;
    EXPECT_NEAR(replayed[i].t_s, r.records[i].scan.t_s, 1e-6) << i;
  }
  EXPECT_EQ(replay.stats().skipped, 0);
  EXPECT_EQ(replay.session().variant, v);
}

TEST_F(SerialFaultsTest, NoSuchPortIsAClearError) {
  SerialSettings s = settings_for("/dev/parkmap-no-such-port", 38400, {180, 50});
  s.advanced.connect_attempts = 1;
  Received r;  // declared before the source, which may still report while it is destroyed
  SerialLiveSource src;
  collect(src, r);
  src.start(s);
  ASSERT_TRUE(test::wait_for([&] { return !r.errors.empty(); }, 5.0));
  EXPECT_EQ(r.errors[0].first, static_cast<int>(lms::LmsErrorKind::kNoSuchPort));
  EXPECT_TRUE(r.errors[0].second.contains("/dev/parkmap-no-such-port"));
  EXPECT_FALSE(src.running());
}

TEST_F(SerialFaultsTest, PermissionDeniedMessageGivesTheDialoutHint) {
  const auto e =
      serial_port_error(QSerialPort::PermissionError, "/dev/ttyUSB0", "Permission denied");
  EXPECT_EQ(e.kind, lms::LmsErrorKind::kPermissionDenied);
  EXPECT_NE(e.message.find("dialout"), std::string::npos);
  EXPECT_NE(e.message.find("/dev/ttyUSB0"), std::string::npos);
}

TEST_F(SerialFaultsTest, ChatteringDeviceIsTheWrongDevice) {
  // A pty whose other end prints text lines, like a modem or a GPS, never an LMS telegram.
  auto port = lms_sim::SimPort::open_pty("");
  std::atomic<bool> stop{false};
  std::thread talker([&] {
    const std::string line = "$GPGGA,123519,4807.038,N,01131.000,E\r\n";
    while (!stop) {
      port.write_some(std::span(reinterpret_cast<const uint8_t*>(line.data()), line.size()));
      std::vector<uint8_t> sink;
      port.read_some(sink);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  SerialSettings s = settings_for(port.host_path(), 38400, {180, 50});
  s.advanced.connect_attempts = 1;
  s.advanced.reply_timeout_s = 0.05;
  s.advanced.probe_tries = 1;
  Received r;  // declared before the source, which may still report while it is destroyed
  SerialLiveSource src;
  collect(src, r);
  src.start(s);
  const bool failed = test::wait_for([&] { return !r.errors.empty(); }, 10.0);
  stop = true;
  talker.join();
  ASSERT_TRUE(failed);
  EXPECT_EQ(r.errors[0].first, static_cast<int>(lms::LmsErrorKind::kWrongDevice));
  EXPECT_TRUE(r.errors[0].second.contains("none is an LMS 2xx telegram"));
}

}  // namespace
}  // namespace parkmap::studio
