#include <gtest/gtest.h>

#include "core/sensor/lms_connection.h"
#include "core/sensor/lms_protocol.h"
#include "tests/core/sensor/fake_lms_link.h"

namespace parkmap::lms {
namespace {

using test::Harness;

LmsOptions options_for(int baud, LmsVariant v, bool mm = false) {
  LmsOptions o;
  o.baud = baud;
  o.angle_deg = v.angle_deg;
  o.resolution_cdeg = v.resolution_cdeg;
  o.units_mm = mm;
  return o;
}

bool streaming(const Harness& h) { return h.conn.state() == LmsState::kStreaming; }

// The received scans are consecutive source scans, starting anywhere.
void expect_scans_match_source(const Harness& h, double unit) {
  ASSERT_FALSE(h.scans.empty());
  size_t start = h.source.size();
  for (size_t k = 0; k < h.source.size(); ++k) {
    if (test::same_scan(h.scans[0], h.source[k], unit)) start = k;
  }
  ASSERT_LT(start, h.source.size()) << "first scan is none of the source's";
  for (size_t i = 0; i < h.scans.size(); ++i) {
    EXPECT_TRUE(test::same_scan(h.scans[i], h.source[(start + i) % h.source.size()], unit))
        << "scan " << i;
  }
}

// Every received scan is one of the source's (nothing corrupted got through).
void expect_each_scan_in_source(const Harness& h, double unit) {
  for (size_t i = 0; i < h.scans.size(); ++i) {
    bool found = false;
    for (const auto& s : h.source) found |= test::same_scan(h.scans[i], s, unit);
    EXPECT_TRUE(found) << "scan " << i << " is none of the source's";
  }
}

TEST(LmsConnection, HandshakeAt38400StreamsTheDeviceScans) {
  const LmsVariant v{180, 50};
  Harness h(options_for(38400, v));
  h.source = test::grid_scans(v, LmsUnits::kCm, 7);
  h.conn.start(h.now);
  ASSERT_TRUE(h.run_until([&] { return streaming(h); }, 5.0));
  EXPECT_EQ(h.link.device.baud(), 38400);
  EXPECT_EQ(h.conn.baud(), 38400);
  EXPECT_EQ(h.link.device.variant(), v);
  EXPECT_EQ(h.conn.software_version(), "V02.30 ");
  // Opened once at 9600, reopened at 38400 after the switch.
  EXPECT_EQ(h.link.opens, 2);
  h.run_for(1.0);
  EXPECT_GE(h.scans.size(), 30u);  // 37.5 Hz
  expect_scans_match_source(h, 0.01);
  EXPECT_EQ(h.conn.stats().crc_errors, 0);
  EXPECT_EQ(h.conn.stats().reconnects, 0);
  EXPECT_TRUE(h.errors.empty());
}

TEST(LmsConnection, MillimetresInterlaced025At500k) {
  const LmsVariant v{100, 25};
  LmsOptions o = options_for(500000, v, true);
  o.reopen_on_baud_switch = false;
  Harness h(o);
  h.interlaced = true;
  h.source = test::grid_scans(v, LmsUnits::kMm, 5);
  h.conn.start(h.now);
  ASSERT_TRUE(h.run_until([&] { return streaming(h); }, 5.0));
  EXPECT_EQ(h.link.device.config().units(), LmsUnits::kMm);
  EXPECT_EQ(h.link.opens, 1);
  h.run_for(1.0);
  EXPECT_GE(h.scans.size(), 15u);  // 18.75 Hz
  expect_scans_match_source(h, 0.001);
  EXPECT_NEAR(h.scans[0].max_range_m, 8.183, 1e-9);
}

TEST(LmsConnection, ScannerLeftStreamingAt500kIsFoundByProbing) {
  const LmsVariant v{180, 100};
  Harness h(options_for(38400, v));
  h.source = test::grid_scans(v, LmsUnits::kCm, 4);
  // A previous session left the scanner at 500000 baud, streaming.
  h.link.device.receive(encode_telegram(kAddressToDevice, request_mode(kModeBaud500k)));
  h.link.device.receive(encode_telegram(kAddressToDevice, request_mode(kModeContinuous)));
  ASSERT_TRUE(h.link.device.streaming());
  h.conn.start(h.now);
  ASSERT_TRUE(h.run_until([&] { return streaming(h); }, 20.0));
  bool found_at_500k = false;
  for (const auto& [s, m] : h.states)
    found_at_500k |= m.find("at 500000 baud") != std::string::npos;
  EXPECT_TRUE(found_at_500k);
  EXPECT_EQ(h.link.device.baud(), 38400);
  h.run_for(0.5);
  expect_scans_match_source(h, 0.01);
}

TEST(LmsConnection, NakedRequestsAreRepeated) {
  const LmsVariant v{180, 100};
  Harness h(options_for(9600, v));
  int refused = 0;
  h.link.device.refuse_request = [&](const Telegram& t) {
    // Refuse the first status request and the first variant request once each.
    if ((t.command() == kCmdStatus && refused == 0) ||
        (t.command() == kCmdVariant && refused == 1)) {
      ++refused;
      return true;
    }
    return false;
  };
  h.conn.start(h.now);
  ASSERT_TRUE(h.run_until([&] { return streaming(h); }, 5.0));
  EXPECT_EQ(refused, 2);
  EXPECT_EQ(h.conn.stats().naks, 2);
  EXPECT_EQ(h.conn.stats().retries, 2);
}

TEST(LmsConnection, SilenceReconnectsWithBackoffAndTheStreamContinues) {
  const LmsVariant v{180, 50};
  Harness h(options_for(38400, v));
  h.source = test::grid_scans(v, LmsUnits::kCm, 6);
  h.conn.start(h.now);
  ASSERT_TRUE(h.run_until([&] { return streaming(h); }, 5.0));
  h.run_for(0.5);
  const size_t before = h.scans.size();
  // Power loss: silent for 2 s, then back at 9600 baud, stopped.
  h.link.device_online = false;
  h.run_for(2.0);
  EXPECT_TRUE(h.saw_error(LmsErrorKind::kSilence));
  EXPECT_NE(h.conn.state(), LmsState::kStreaming);
  h.link.device.power_cycle();
  h.link.device_online = true;
  ASSERT_TRUE(h.run_until([&] { return streaming(h); }, 15.0));
  EXPECT_EQ(h.conn.stats().reconnects, 1);
  h.run_for(0.5);
  EXPECT_GT(h.scans.size(), before + 10);
  expect_scans_match_source(h, 0.01);
}

TEST(LmsConnection, NoSuchPortIsReportedAndGivesUpAfterTheAttempts) {
  LmsOptions o = options_for(38400, {180, 50});
  o.connect_attempts = 3;
  Harness h(o);
  h.link.open_error = TransportError{LmsErrorKind::kNoSuchPort, "no such port /dev/fake"};
  h.conn.start(h.now);
  h.run_for(3.0);
  EXPECT_EQ(h.conn.state(), LmsState::kFailed);
  EXPECT_EQ(h.link.opens, 3);
  ASSERT_EQ(h.errors.size(), 3u);
  EXPECT_EQ(h.errors[0].first, LmsErrorKind::kNoSuchPort);
  // Backoff doubles: attempts at 0, 0.25 s and 0.75 s.
  EXPECT_EQ(h.conn.stats().attempts, 3);
}

TEST(LmsConnection, SilentPortMeansNoResponse) {
  LmsOptions o = options_for(38400, {180, 50});
  o.connect_attempts = 1;
  Harness h(o);
  h.link.device_online = false;
  h.conn.start(h.now);
  ASSERT_TRUE(h.run_until([&] { return h.conn.state() == LmsState::kFailed; }, 30.0));
  ASSERT_EQ(h.errors.size(), 1u);
  EXPECT_EQ(h.errors[0].first, LmsErrorKind::kNoResponse);
  EXPECT_NE(h.errors[0].second.find("9600, 38400, 19200, 500000"), std::string::npos);
}

TEST(LmsConnection, NoiseWithoutTelegramsMeansWrongDevice) {
  LmsOptions o = options_for(38400, {180, 50});
  o.connect_attempts = 1;
  Harness h(o);
  h.link.device_online = false;
  h.conn.start(h.now);
  // Something chatters on the line that never forms an LMS telegram.
  ASSERT_TRUE(h.run_until(
      [&] {
        h.link.to_host.insert(h.link.to_host.end(), {'O', 'K', '\r', '\n'});
        return h.conn.state() == LmsState::kFailed;
      },
      30.0));
  ASSERT_EQ(h.errors.size(), 1u);
  EXPECT_EQ(h.errors[0].first, LmsErrorKind::kWrongDevice);
}

TEST(LmsConnection, AdapterThatCannotDoTheRateIsABaudMismatch) {
  LmsOptions o = options_for(500000, {180, 50});
  o.connect_attempts = 1;
  Harness h(o);
  h.link.adapter_cannot = {500000};
  h.conn.start(h.now);
  ASSERT_TRUE(h.run_until([&] { return h.conn.state() == LmsState::kFailed; }, 10.0));
  ASSERT_FALSE(h.errors.empty());
  EXPECT_EQ(h.errors.back().first, LmsErrorKind::kBaudMismatch);
  EXPECT_NE(h.errors.back().second.find("500000"), std::string::npos);
}

TEST(LmsConnection, CorruptedFramesAreDroppedNeverDelivered) {
  const LmsVariant v{180, 50};
  Harness h(options_for(500000, v));
  h.source = test::grid_scans(v, LmsUnits::kCm, 9);
  std::mt19937 rng(3);
  int corrupted = 0;
  h.conn.start(h.now);
  ASSERT_TRUE(h.run_until([&] { return streaming(h); }, 5.0));
  h.link.corrupt = [&](std::vector<uint8_t>& f) {
    if (rng() % 100 == 0) {
      f[rng() % f.size()] ^= static_cast<uint8_t>(1u << (rng() % 8));
      ++corrupted;
    }
  };
  const size_t before = h.scans.size();
  h.run_for(8.0);
  const size_t got = h.scans.size() - before;
  EXPECT_GT(corrupted, 0);
  EXPECT_GE(got + corrupted, h.sent - 2 - before);
  EXPECT_GE(static_cast<double>(got), 0.98 * (h.sent - before - 2));
  expect_each_scan_in_source(h, 0.01);
  EXPECT_GE(h.conn.stats().crc_errors + h.conn.stats().bad_scans, 1);
}

TEST(LmsConnection, StopEndsContinuousOutput) {
  Harness h(options_for(19200, {180, 100}));
  h.conn.start(h.now);
  ASSERT_TRUE(h.run_until([&] { return streaming(h); }, 5.0));
  EXPECT_TRUE(h.link.device.streaming());
  h.conn.stop(h.now);
  EXPECT_FALSE(h.link.device.streaming());
  EXPECT_EQ(h.conn.state(), LmsState::kStopped);
  EXPECT_FALSE(h.link.is_open);
}

TEST(LmsConnection, InvalidSettingsFailAtOnce) {
  Harness h(options_for(115200, {180, 50}));
  h.conn.start(h.now);
  EXPECT_EQ(h.conn.state(), LmsState::kFailed);
  EXPECT_EQ(h.errors.at(0).first, LmsErrorKind::kRefused);
  Harness h2(options_for(38400, {180, 25}));
  h2.conn.start(h2.now);
  EXPECT_EQ(h2.conn.state(), LmsState::kFailed);
}

}  // namespace
}  // namespace parkmap::lms
