// CRC and framing against telegrams published in the SICK LMS 2xx telegram listing and used by
// the sicktoolbox / ROS sicklms drivers.
#include <gtest/gtest.h>

#include "core/sensor/lms_commands.h"
#include "core/sensor/lms_crc.h"
#include "core/sensor/lms_protocol.h"
#include "core/sensor/lms_telegram.h"

namespace parkmap::lms {
namespace {

using Bytes = std::vector<uint8_t>;

TEST(LmsCrc, KnownTelegrams) {
  // {telegram without CRC, CRC low byte, CRC high byte}
  struct Known {
    Bytes body;
    uint8_t lo, hi;
  };
  const std::vector<Known> known = {
      {{0x02, 0x00, 0x02, 0x00, 0x20, 0x25}, 0x35, 0x08},  // stop continuous output
      {{0x02, 0x00, 0x02, 0x00, 0x20, 0x24}, 0x34, 0x08},  // start continuous output
      {{0x02, 0x00, 0x01, 0x00, 0x31}, 0x15, 0x12},        // status request
      {{0x02, 0x00, 0x02, 0x00, 0x20, 0x42}, 0x52, 0x08},  // 9600 baud
      {{0x02, 0x00, 0x02, 0x00, 0x20, 0x40}, 0x50, 0x08},  // 38400 baud
      {{0x02, 0x00, 0x02, 0x00, 0x20, 0x48}, 0x58, 0x08},  // 500000 baud
      {{0x02, 0x00, 0x05, 0x00, 0x3B, 0xB4, 0x00, 0x32, 0x00}, 0x3B, 0x1F},  // variant 180/0.5
  };
  for (const auto& k : known) {
    const uint16_t crc = crc16(k.body);
    EXPECT_EQ(crc & 0xFF, k.lo);
    EXPECT_EQ(crc >> 8, k.hi);
  }
  EXPECT_EQ(crc16({}), 0);
}

TEST(LmsTelegram, EncodeBuildsTheWireBytes) {
  EXPECT_EQ(encode_telegram(kAddressToDevice, request_mode(kModeStop)),
            (Bytes{0x02, 0x00, 0x02, 0x00, 0x20, 0x25, 0x35, 0x08}));
  EXPECT_EQ(encode_telegram(kAddressToDevice, request_status()),
            (Bytes{0x02, 0x00, 0x01, 0x00, 0x31, 0x15, 0x12}));
  // Length is little-endian: a 300-byte payload has length bytes 2C 01.
  const Bytes big(300, 0xB0);
  const auto frame = encode_telegram(kAddressFromDevice, big);
  ASSERT_EQ(frame.size(), 306u);
  EXPECT_EQ(frame[1], 0x80);
  EXPECT_EQ(frame[2], 0x2C);
  EXPECT_EQ(frame[3], 0x01);
  EXPECT_THROW(encode_telegram(0, Bytes{}), std::invalid_argument);
  EXPECT_THROW(encode_telegram(0, Bytes(kMaxPayload + 1, 1)), std::invalid_argument);
}

TEST(LmsTelegram, DecodeSingleTelegramChecksEveryField) {
  const Bytes good = {0x02, 0x00, 0x02, 0x00, 0x20, 0x25, 0x35, 0x08};
  Telegram t;
  std::string error;
  ASSERT_TRUE(decode_single_telegram(good, t, error)) << error;
  EXPECT_EQ(t.address, 0x00);
  EXPECT_EQ(t.command(), 0x20);
  ASSERT_EQ(t.data().size(), 1u);
  EXPECT_EQ(t.data()[0], 0x25);

  Bytes bad_crc = good;
  bad_crc[7] ^= 0x01;
  EXPECT_FALSE(decode_single_telegram(bad_crc, t, error));
  EXPECT_EQ(error, "CRC mismatch");

  Bytes bad_stx = good;
  bad_stx[0] = 0x03;
  EXPECT_FALSE(decode_single_telegram(bad_stx, t, error));
  EXPECT_NE(error.find("STX"), std::string::npos);

  EXPECT_FALSE(decode_single_telegram(Bytes(good.begin(), good.begin() + 5), t, error));
  EXPECT_NE(error.find("too short"), std::string::npos);

  Bytes extra = good;
  extra.push_back(0);
  EXPECT_FALSE(decode_single_telegram(extra, t, error));
  EXPECT_NE(error.find("length field says 8 bytes, telegram has 9"), std::string::npos);

  Bytes zero_len = {0x02, 0x00, 0x00, 0x00, 0x20, 0x00, 0x00};
  EXPECT_FALSE(decode_single_telegram(zero_len, t, error));
  EXPECT_NE(error.find("length field 0"), std::string::npos);
}

}  // namespace
}  // namespace parkmap::lms
