// Requests are compared with frames built by hand from the telegram listing; replies are
// hand-built frames parsed back.
#include <gtest/gtest.h>

#include "core/sensor/lms_commands.h"
#include "core/sensor/lms_crc.h"
#include "core/sensor/lms_protocol.h"

namespace parkmap::lms {
namespace {

using Bytes = std::vector<uint8_t>;

// A frame from its header and payload, with the CRC appended by hand (little-endian).
Bytes frame(uint8_t address, const Bytes& payload) {
  Bytes f = {0x02, address, static_cast<uint8_t>(payload.size()),
             static_cast<uint8_t>(payload.size() >> 8)};
  f.insert(f.end(), payload.begin(), payload.end());
  const uint16_t crc = crc16(f);
  f.push_back(static_cast<uint8_t>(crc));
  f.push_back(static_cast<uint8_t>(crc >> 8));
  return f;
}

Telegram device_telegram(const Bytes& payload) { return Telegram{kAddressFromDevice, payload}; }

TEST(LmsCommands, RequestsMatchTheTelegramListing) {
  EXPECT_EQ(encode_telegram(kAddressToDevice, request_mode(kModeContinuous)),
            (Bytes{0x02, 0x00, 0x02, 0x00, 0x20, 0x24, 0x34, 0x08}));
  EXPECT_EQ(encode_telegram(kAddressToDevice, request_mode(*baud_mode(500000))),
            (Bytes{0x02, 0x00, 0x02, 0x00, 0x20, 0x48, 0x58, 0x08}));
  EXPECT_EQ(encode_telegram(kAddressToDevice, request_variant({180, 50})),
            (Bytes{0x02, 0x00, 0x05, 0x00, 0x3B, 0xB4, 0x00, 0x32, 0x00, 0x3B, 0x1F}));
  EXPECT_EQ(request_variant({100, 25}), (Bytes{0x3B, 0x64, 0x00, 0x19, 0x00}));
  EXPECT_EQ(request_installation_mode(),
            (Bytes{0x20, 0x00, 'S', 'I', 'C', 'K', '_', 'L', 'M', 'S'}));
  EXPECT_EQ(request_installation_mode("abc"),
            (Bytes{0x20, 0x00, 'a', 'b', 'c', ' ', ' ', ' ', ' ', ' '}));
  EXPECT_EQ(request_status(), (Bytes{0x31}));
  EXPECT_EQ(request_config_read(), (Bytes{0x74}));
  LmsConfig c;
  c.set_units(LmsUnits::kMm);
  c.set_measuring_mode(kMeasuringMode8m80mReflector);
  const Bytes w = request_config_write(c);
  ASSERT_EQ(w.size(), 35u);
  EXPECT_EQ(w[0], 0x77);
  EXPECT_EQ(w[6], 0x01);  // byte 5 of the block: measuring mode
  EXPECT_EQ(w[7], 0x01);  // byte 6 of the block: units mm
}

TEST(LmsCommands, BaudModes) {
  EXPECT_EQ(baud_mode(9600), 0x42);
  EXPECT_EQ(baud_mode(19200), 0x41);
  EXPECT_EQ(baud_mode(38400), 0x40);
  EXPECT_EQ(baud_mode(500000), 0x48);
  EXPECT_FALSE(baud_mode(115200));
  for (const int b : {9600, 19200, 38400, 500000}) EXPECT_EQ(baud_of_mode(*baud_mode(b)), b);
  EXPECT_EQ(baud_of_mode(0x24), 0);
}

TEST(LmsCommands, ModeReply) {
  std::string error;
  const auto r = parse_mode_reply(device_telegram({0xA0, 0x00, 0x10}), error);
  ASSERT_TRUE(r) << error;
  EXPECT_EQ(r->result, 0x00);
  EXPECT_EQ(r->status, 0x10);
  EXPECT_EQ(parse_mode_reply(device_telegram({0xA0, 0x01, 0x00}), error)->result, 0x01);
  EXPECT_FALSE(parse_mode_reply(device_telegram({0xA0, 0x00}), error));
  EXPECT_NE(error.find("expected 2"), std::string::npos);
  EXPECT_FALSE(parse_mode_reply(device_telegram({0xB1, 0x00, 0x00}), error));
  EXPECT_EQ(error, "expected operating-mode reply 0xA0, got command 0xB1");
}

TEST(LmsCommands, StatusReply) {
  Bytes p = {0xB1, 'V', '0', '2', '.', '3', '0', ' ', 0x25, 0x00};
  p.resize(1 + kStatusDataBytes, 0xEE);
  p.push_back(0x80);  // status byte: pollution
  std::string error;
  const auto r = parse_status_reply(device_telegram(p), error);
  ASSERT_TRUE(r) << error;
  EXPECT_EQ(r->software_version, "V02.30 ");
  EXPECT_EQ(r->operating_mode, 0x25);
  EXPECT_EQ(r->device_status, 0x00);
  EXPECT_EQ(r->block.size(), kStatusDataBytes);
  EXPECT_TRUE(status_pollution(r->status));
  EXPECT_EQ(status_severity(r->status), 0);

  Bytes binary = p;
  binary[2] = 0x01;
  EXPECT_FALSE(parse_status_reply(device_telegram(binary), error));
  EXPECT_NE(error.find("not ASCII"), std::string::npos);
  EXPECT_FALSE(parse_status_reply(device_telegram({0xB1, 'V', 0}), error));
}

TEST(LmsCommands, ConfigReplies) {
  Bytes p = {0xF4};
  for (size_t i = 0; i < kConfigBytes; ++i) p.push_back(static_cast<uint8_t>(i == 6 ? 1 : i + 10));
  p.push_back(0x00);
  std::string error;
  const auto c = parse_config_reply(device_telegram(p), error);
  ASSERT_TRUE(c) << error;
  EXPECT_EQ(c->measuring_mode(), 15);
  EXPECT_EQ(c->units(), LmsUnits::kMm);
  EXPECT_EQ(c->bytes[33], 43);

  Bytes w = {0xF7, 0x01};
  w.insert(w.end(), c->bytes.begin(), c->bytes.end());
  w.push_back(0x00);
  const auto wr = parse_config_write_reply(device_telegram(w), error);
  ASSERT_TRUE(wr) << error;
  EXPECT_TRUE(wr->accepted);
  EXPECT_EQ(wr->config, *c);
  w[1] = 0x00;
  EXPECT_FALSE(parse_config_write_reply(device_telegram(w), error)->accepted);
  EXPECT_FALSE(parse_config_reply(device_telegram({0xF4, 1, 2, 0}), error));
}

TEST(LmsCommands, VariantReply) {
  // Hand-built wire frame for "accepted, 100 deg, 0.25 deg".
  const Bytes wire = frame(0x80, {0xBB, 0x01, 0x64, 0x00, 0x19, 0x00, 0x10});
  Telegram t;
  std::string error;
  ASSERT_TRUE(decode_single_telegram(wire, t, error)) << error;
  const auto r = parse_variant_reply(t, error);
  ASSERT_TRUE(r) << error;
  EXPECT_TRUE(r->accepted);
  EXPECT_EQ(r->variant, (LmsVariant{100, 25}));
  EXPECT_EQ(r->status, 0x10);
  EXPECT_FALSE(parse_variant_reply(device_telegram({0xBB, 0x01, 0x64, 0}), error));
}

TEST(LmsVariant, ParseAndGeometry) {
  const auto v = LmsVariant::parse("180x0.5");
  ASSERT_TRUE(v);
  EXPECT_EQ(*v, (LmsVariant{180, 50}));
  EXPECT_EQ(v->beam_count(), 361);
  EXPECT_DOUBLE_EQ(v->scan_rate_hz(), 37.5);
  EXPECT_NEAR(v->angle_min_rad(), -kPi / 2, 1e-12);
  EXPECT_EQ(v->to_string(), "180x0.5");
  EXPECT_EQ(LmsVariant::parse("100x0.25")->beam_count(), 401);
  EXPECT_EQ(LmsVariant::parse("100x1")->beam_count(), 101);
  EXPECT_EQ(LmsVariant::parse("180x1")->partials(), 1);
  EXPECT_FALSE(LmsVariant::parse("180x0.25"));  // not available at 180 deg
  EXPECT_FALSE(LmsVariant::parse("90x1"));
  EXPECT_FALSE(LmsVariant::parse("180"));
  EXPECT_FALSE(LmsVariant::parse("180x0.5deg"));
}

}  // namespace
}  // namespace parkmap::lms
