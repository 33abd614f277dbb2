#include <gtest/gtest.h>

#include "core/sensor/lms_measurement.h"
#include "core/sensor/lms_protocol.h"
#include "core/sensor/lms_scan_assembler.h"
#include "core/sensor/lms_scan_decoder.h"

namespace parkmap::lms {
namespace {

using Bytes = std::vector<uint8_t>;

Telegram device_telegram(const Bytes& payload) { return Telegram{kAddressFromDevice, payload}; }

TEST(LmsMeasurement, CountWordBitsByHand) {
  // 3 values, mm units (bit 14), partial scan (bit 13) with index 2 (bits 11-12):
  // 0x0003 | 0x4000 | 0x2000 | 0x1000 = 0x7003 -> bytes 03 70.
  const Bytes p = {0xB0, 0x03, 0x70, 0xE8, 0x03, 0xF7, 0x1F, 0x34, 0x32, 0x00};
  std::string error;
  const auto m = parse_measured_values(device_telegram(p), error);
  ASSERT_TRUE(m) << error;
  EXPECT_EQ(m->units, LmsUnits::kMm);
  EXPECT_TRUE(m->partial);
  EXPECT_EQ(m->partial_index, 2);
  ASSERT_EQ(m->values.size(), 3u);
  EXPECT_EQ(m->values[0], 1000);
  EXPECT_EQ(m->values[1], 8183);    // first error code
  EXPECT_EQ(m->values[2], 0x3234);  // range 0x1234 with field flag bit 13 set
  EXPECT_EQ(build_measured_values_payload(*m), p);
}

TEST(LmsMeasurement, ParseErrors) {
  std::string error;
  EXPECT_FALSE(parse_measured_values(device_telegram({0xA0, 0x00, 0x00}), error));
  EXPECT_NE(error.find("0xB0"), std::string::npos);
  EXPECT_FALSE(parse_measured_values(device_telegram({0xB0, 0x01}), error));
  EXPECT_NE(error.find("too short"), std::string::npos);
  // Says 3 values, carries 1.
  EXPECT_FALSE(parse_measured_values(device_telegram({0xB0, 0x03, 0x00, 0x01, 0x00, 0x00}), error));
  EXPECT_NE(error.find("says 3 values"), std::string::npos);
  // Units code 2 (dm) is not supported.
  EXPECT_FALSE(parse_measured_values(device_telegram({0xB0, 0x01, 0x80, 0x01, 0x00, 0x00}), error));
  EXPECT_NE(error.find("units code 2"), std::string::npos);
  // Extra trailing bytes (scan indices) before the status are accepted.
  const auto m =
      parse_measured_values(device_telegram({0xB0, 0x01, 0x00, 0x05, 0x00, 0x77, 0x10}), error);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->values, std::vector<uint16_t>{5});
  EXPECT_EQ(m->status, 0x10);
}

TEST(LmsMeasurement, RangeMasksAndErrorCodes) {
  EXPECT_EQ(range_mask(kMeasuringMode8m80mFieldsDazzle), 0x1FFF);
  EXPECT_EQ(range_mask(kMeasuringMode8m80mFieldsABC), 0x1FFF);
  EXPECT_EQ(range_mask(kMeasuringMode16mFieldsAB), 0x3FFF);
  EXPECT_EQ(range_mask(kMeasuringMode32mReflector), 0x7FFF);
  EXPECT_EQ(range_mask(kMeasuringMode32mImmediate), 0xFFFF);
  EXPECT_EQ(first_error_code(kMeasuringMode8m80mFieldsDazzle), 8183);
  EXPECT_EQ(no_return_code(kMeasuringMode8m80mFieldsDazzle), 8191);
}

TEST(LmsMeasurement, ToLaserScanMapsErrorCodesToInvalidBeams) {
  // 180 x 1 deg: 181 values. Beam 0 = 1.00 m, beam 90 = field flag + 12.34 m, beam 180 = 8191.
  std::vector<uint16_t> v(181, 500);
  v[0] = 100;
  v[90] = 0x2000 | 1234;
  v[180] = 8191;
  for (int code = 8183; code <= 8191; ++code)
    v[static_cast<size_t>(code - 8183 + 10)] = static_cast<uint16_t>(code);
  v[30] = 0;
  const LaserScan s = to_laser_scan(v, {180, 100}, LmsUnits::kCm, 0, 12.5);
  ASSERT_EQ(s.size(), 181);
  EXPECT_DOUBLE_EQ(s.t_s, 12.5);
  EXPECT_NEAR(s.angle_min_rad, -kPi / 2, 1e-12);
  EXPECT_NEAR(s.angle_increment_rad, kPi / 180, 1e-12);
  EXPECT_NEAR(s.angle(180), kPi / 2, 1e-9);
  EXPECT_NEAR(s.max_range_m, 81.83, 1e-9);
  EXPECT_FLOAT_EQ(s.ranges_m[0], 1.0f);
  EXPECT_FLOAT_EQ(s.ranges_m[90], 12.34f);  // flag bits masked off
  EXPECT_TRUE(s.is_valid(90));
  for (int i = 10; i <= 18; ++i) EXPECT_FALSE(s.is_valid(i)) << i;
  EXPECT_FALSE(s.is_valid(180));
  EXPECT_FALSE(s.is_valid(30));
  EXPECT_TRUE(s.is_valid(19));
  // In mm the same code means a thousandth of the distance; 16 m mode keeps bit 13.
  const LaserScan mm = to_laser_scan(v, {180, 100}, LmsUnits::kMm, kMeasuringMode16mFieldsAB, 0);
  EXPECT_FLOAT_EQ(mm.ranges_m[0], 0.1f);
  EXPECT_FLOAT_EQ(mm.ranges_m[90], (0x2000 + 1234) * 0.001f);
  EXPECT_TRUE(mm.is_valid(180));  // 8191 is a range in the 16 m mode
}

TEST(LmsScanAssembler, PartialBeams) {
  EXPECT_EQ(partial_indices({180, 50}), (std::vector<int>{0, 2}));
  EXPECT_EQ(partial_indices({100, 25}), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(partial_indices({180, 100}), (std::vector<int>{0}));
  const auto p0 = partial_beams({180, 50}, 0);
  const auto p2 = partial_beams({180, 50}, 2);
  ASSERT_EQ(p0.size(), 181u);
  ASSERT_EQ(p2.size(), 180u);
  EXPECT_EQ(p0[1], 2);
  EXPECT_EQ(p2[0], 1);
  EXPECT_EQ(p2[179], 359);
  EXPECT_EQ(partial_beams({100, 25}, 3).size(), 100u);
  EXPECT_EQ(partial_beams({100, 25}, 0).size(), 101u);
}

TEST(LmsScanAssembler, InterlacedPartialsMakeOneFullScan) {
  const LmsVariant v{100, 25};
  std::vector<uint16_t> full(401);
  for (size_t i = 0; i < full.size(); ++i) full[i] = static_cast<uint16_t>(100 + i);
  const auto parts = to_telegram_values(full, v, LmsUnits::kCm, true);
  ASSERT_EQ(parts.size(), 4u);
  ScanAssembler a(v);
  std::string error;
  for (size_t k = 0; k + 1 < parts.size(); ++k) EXPECT_FALSE(a.add(parts[k], error));
  const auto done = a.add(parts.back(), error);
  ASSERT_TRUE(done) << error;
  EXPECT_EQ(*done, full);
  // Missing partial 1: the cycle is dropped and counted, the next complete one comes through.
  EXPECT_FALSE(a.add(parts[0], error));
  EXPECT_FALSE(a.add(parts[2], error));
  EXPECT_FALSE(a.add(parts[3], error));
  EXPECT_EQ(a.incomplete_cycles(), 1);
  for (size_t k = 0; k + 1 < parts.size(); ++k) EXPECT_FALSE(a.add(parts[k], error));
  EXPECT_EQ(*a.add(parts.back(), error), full);
  // Not interlaced: one telegram with all values.
  const auto whole = to_telegram_values(full, v, LmsUnits::kCm, false);
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_FALSE(whole[0].partial);
  EXPECT_EQ(*a.add(whole[0], error), full);
}

TEST(LmsScanAssembler, WrongCountIsRejected) {
  ScanAssembler a({180, 50});
  MeasuredValues m;
  m.values.assign(181, 5);
  std::string error;
  EXPECT_FALSE(a.add(m, error));
  EXPECT_EQ(error, "scan has 181 values, variant 180x0.5 expects 361");
  m.partial = true;
  m.partial_index = 2;  // offset 0.5 deg carries 180 values, not 181
  EXPECT_FALSE(a.add(m, error));
  EXPECT_NE(error.find("partial scan 2 has 181 values"), std::string::npos);
}

TEST(LmsScanAssembler, ToValuesResamplesAndQuantises) {
  LaserScan s;
  s.angle_min_rad = -kPi / 2;
  s.angle_increment_rad = kPi / 180;  // 1 deg, 181 beams
  s.max_range_m = 50.0;
  s.ranges_m.assign(181, 10.004f);
  s.ranges_m[0] = 60.0f;  // beyond the scan's max range
  s.ranges_m[1] = 0.0f;
  s.mark_valid_by_range();
  s.ranges_m[2] = 3.0f;
  s.valid[2] = 0;  // explicitly invalid
  // Same geometry: one value per beam.
  const auto same = to_values(s, {180, 100}, LmsUnits::kCm, 0);
  ASSERT_EQ(same.size(), 181u);
  EXPECT_EQ(same[0], 8191);
  EXPECT_EQ(same[1], 8191);
  EXPECT_EQ(same[2], 8191);
  EXPECT_EQ(same[3], 1000);
  // Finer variant: 0.5 deg beams take the nearest 1 deg beam.
  const auto fine = to_values(s, {180, 50}, LmsUnits::kMm, 0);
  ASSERT_EQ(fine.size(), 361u);
  EXPECT_EQ(fine[7], 8191);  // 10.004 m does not fit the 8 m mm mode
  // 100 deg variant covers beams 40..140 of the 180 deg scan.
  const auto narrow = to_values(s, {100, 100}, LmsUnits::kCm, 0);
  ASSERT_EQ(narrow.size(), 101u);
  EXPECT_EQ(narrow[0], 1000);
}

TEST(LmsScanDecoder, FollowsVariantAndConfigurationReplies) {
  LmsScanDecoder d({180, 50});
  std::string error;
  // Accepted variant reply 180 x 1.
  EXPECT_FALSE(
      d.on_telegram(device_telegram({0xBB, 0x01, 0xB4, 0x00, 0x64, 0x00, 0x00}), 0, error));
  EXPECT_EQ(d.variant(), (LmsVariant{180, 100}));
  // A refused one does not change it.
  EXPECT_FALSE(
      d.on_telegram(device_telegram({0xBB, 0x00, 0x64, 0x00, 0x19, 0x00, 0x00}), 0, error));
  EXPECT_EQ(d.variant(), (LmsVariant{180, 100}));
  // Configuration reply with measuring mode 16 m.
  Bytes cfg(1 + 34 + 1, 0);
  cfg[0] = 0xF4;
  cfg[1 + 5] = kMeasuringMode16mFieldsAB;
  d.on_telegram(device_telegram(cfg), 0, error);
  EXPECT_EQ(d.measuring_mode(), kMeasuringMode16mFieldsAB);
  MeasuredValues m;
  m.values.assign(181, 9000);
  const auto scan = d.on_telegram(device_telegram(build_measured_values_payload(m)), 3.0, error);
  ASSERT_TRUE(scan) << error;
  EXPECT_EQ(scan->size(), 181);
  EXPECT_FLOAT_EQ(scan->ranges_m[5], 90.0f);
  EXPECT_EQ(d.scans(), 1);
  m.values.assign(361, 1);
  EXPECT_FALSE(d.on_telegram(device_telegram(build_measured_values_payload(m)), 3.0, error));
  EXPECT_EQ(d.rejected(), 1);
}

}  // namespace
}  // namespace parkmap::lms
