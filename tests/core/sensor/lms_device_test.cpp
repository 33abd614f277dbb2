#include <gtest/gtest.h>

#include "core/sensor/lms_device.h"
#include "core/sensor/lms_protocol.h"
#include "core/sensor/lms_scan_decoder.h"

namespace parkmap::lms {
namespace {

using Bytes = std::vector<uint8_t>;

// Sends one request and splits the answer into ACK/NAK bytes and reply telegrams.
struct Answer {
  std::vector<DecodedItem> items;
  std::optional<int> new_baud;
};

Answer ask(LmsDevice& dev, const Bytes& payload) {
  const auto r = dev.receive(encode_telegram(kAddressToDevice, payload));
  Answer a;
  a.new_baud = r.new_baud;
  TelegramDecoder d(kAddressFromDevice);
  d.feed(r.bytes, a.items);
  return a;
}

TEST(LmsDevice, StopRequestIsAcknowledgedAndAnswered) {
  LmsDevice dev;
  const Bytes wire = {0x02, 0x00, 0x02, 0x00, 0x20, 0x25, 0x35, 0x08};
  const auto r = dev.receive(wire);
  // ACK, then reply 0xA0 "done" with status 0: 06 02 80 03 00 A0 00 00 CRC CRC.
  ASSERT_EQ(r.bytes.size(), 1u + 9u);
  EXPECT_EQ(r.bytes[0], kAck);
  EXPECT_EQ(Bytes(r.bytes.begin() + 1, r.bytes.begin() + 8),
            (Bytes{0x02, 0x80, 0x03, 0x00, 0xA0, 0x00, 0x00}));
  EXPECT_FALSE(dev.streaming());
}

TEST(LmsDevice, CorruptedOrUnknownRequestGetsNak) {
  LmsDevice dev;
  Bytes wire = {0x02, 0x00, 0x02, 0x00, 0x20, 0x24, 0x34, 0x09};  // CRC high byte wrong
  EXPECT_EQ(dev.receive(wire).bytes, Bytes{kNak});
  EXPECT_FALSE(dev.streaming());
  EXPECT_EQ(ask(dev, {0x10}).items.at(0).kind, DecodedItem::Kind::kNak);  // unknown command
  EXPECT_EQ(dev.naks_sent(), 2);
}

TEST(LmsDevice, ModesPasswordBaudAndStreaming) {
  LmsDevice dev;
  auto a = ask(dev, request_installation_mode("WRONG"));
  ASSERT_EQ(a.items.size(), 2u);
  EXPECT_EQ(a.items[1].telegram.data()[0], 0x01);  // refused
  a = ask(dev, request_installation_mode());
  EXPECT_EQ(a.items[1].telegram.data()[0], 0x00);
  EXPECT_EQ(dev.operating_mode(), kModeInstallation);
  a = ask(dev, request_mode(kModeBaud500k));
  EXPECT_EQ(a.new_baud, 500000);
  EXPECT_EQ(dev.baud(), 500000);
  a = ask(dev, request_mode(kModeContinuous));
  EXPECT_TRUE(dev.streaming());
  a = ask(dev, request_mode(0x99));
  EXPECT_EQ(a.items[1].telegram.data()[0], 0x02);
  dev.power_cycle();
  EXPECT_EQ(dev.baud(), 9600);
  EXPECT_FALSE(dev.streaming());
}

TEST(LmsDevice, StatusConfigurationAndVariant) {
  LmsDevice dev;
  std::string error;
  auto a = ask(dev, request_status());
  const auto st = parse_status_reply(a.items.at(1).telegram, error);
  ASSERT_TRUE(st) << error;
  EXPECT_EQ(st->software_version, "V02.30 ");
  EXPECT_EQ(st->operating_mode, kModeStop);

  // Writing the configuration needs installation mode.
  LmsConfig c = dev.config();
  c.set_units(LmsUnits::kMm);
  a = ask(dev, request_config_write(c));
  EXPECT_FALSE(parse_config_write_reply(a.items.at(1).telegram, error)->accepted);
  ask(dev, request_installation_mode());
  a = ask(dev, request_config_write(c));
  EXPECT_TRUE(parse_config_write_reply(a.items.at(1).telegram, error)->accepted);
  a = ask(dev, request_config_read());
  EXPECT_EQ(parse_config_reply(a.items.at(1).telegram, error)->units(), LmsUnits::kMm);

  a = ask(dev, request_variant({100, 25}));
  auto v = parse_variant_reply(a.items.at(1).telegram, error);
  EXPECT_TRUE(v->accepted);
  EXPECT_EQ(dev.variant(), (LmsVariant{100, 25}));
  a = ask(dev, request_variant({180, 25}));
  v = parse_variant_reply(a.items.at(1).telegram, error);
  EXPECT_FALSE(v->accepted);
  EXPECT_EQ(v->variant, (LmsVariant{100, 25}));
}

TEST(LmsDevice, ScanTelegramsDecodeToTheScan) {
  LmsDevice dev;
  LaserScan s;
  s.angle_min_rad = -kPi / 2;
  s.angle_increment_rad = kPi / 360;
  s.max_range_m = 80.0;
  for (int i = 0; i < 361; ++i) s.ranges_m.push_back(static_cast<float>(1 + i) * 0.01f * 7.0f);
  s.mark_valid_by_range();
  for (const bool interlaced : {false, true}) {
    const auto frames = dev.scan_telegrams(s, interlaced);
    ASSERT_EQ(frames.size(), interlaced ? 2u : 1u);
    LmsScanDecoder decoder(dev.variant());
    std::optional<LaserScan> got;
    for (const auto& f : frames) {
      Telegram t;
      std::string error;
      ASSERT_TRUE(decode_single_telegram(f, t, error)) << error;
      got = decoder.on_telegram(t, 1.0, error);
    }
    ASSERT_TRUE(got);
    ASSERT_EQ(got->size(), 361);
    for (int i = 0; i < 361; ++i) EXPECT_NEAR(got->ranges_m[i], s.ranges_m[i], 0.005) << i;
  }
}

}  // namespace
}  // namespace parkmap::lms
