#include "core/sensor/lms_measurement.h"

#include "core/sensor/lms_protocol.h"

namespace parkmap::lms {

uint16_t range_mask(uint8_t measuring_mode) {
  switch (measuring_mode) {
    case kMeasuringMode16mReflector:
    case kMeasuringMode16mFieldsAB:
      return 0x3FFF;
    case kMeasuringMode32mReflector:
    case kMeasuringMode32mFieldA:
      return 0x7FFF;
    case kMeasuringMode32mImmediate:
      return 0xFFFF;
    default:
      return 0x1FFF;
  }
}

std::optional<MeasuredValues> parse_measured_values(const Telegram& t, std::string& error) {
  if (t.command() != kReplyMeasuredValues) {
    error = "not a measured-values telegram (command 0xB0)";
    return std::nullopt;
  }
  const auto d = t.data();
  if (d.size() < 3) {
    error = "measured-values telegram too short for the count word and status";
    return std::nullopt;
  }
  const uint16_t count_word = static_cast<uint16_t>(d[0] | (d[1] << 8));
  const size_t n = count_word & 0x03FF;
  const int unit_bits = (count_word >> 14) & 0x03;
  if (unit_bits > 1) {
    error = "count word has unsupported units code " + std::to_string(unit_bits) +
            " (expected 0 = cm or 1 = mm)";
    return std::nullopt;
  }
  if (d.size() < 2 + 2 * n + 1) {
    error = "count word says " + std::to_string(n) + " values but the telegram has room for " +
            std::to_string((d.size() - 3) / 2);
    return std::nullopt;
  }
  MeasuredValues m;
  m.units = unit_bits == 1 ? LmsUnits::kMm : LmsUnits::kCm;
  m.partial = (count_word & 0x2000) != 0;
  m.partial_index = (count_word >> 11) & 0x03;
  m.values.resize(n);
  for (size_t i = 0; i < n; ++i) {
    m.values[i] = static_cast<uint16_t>(d[2 + 2 * i] | (d[3 + 2 * i] << 8));
  }
  m.status = d.back();
  return m;
}

std::vector<uint8_t> build_measured_values_payload(const MeasuredValues& m) {
  std::vector<uint8_t> p;
  p.reserve(4 + 2 * m.values.size());
  p.push_back(kReplyMeasuredValues);
  uint16_t count_word = static_cast<uint16_t>(m.values.size() & 0x03FF);
  if (m.partial) count_word |= 0x2000;
  count_word |= static_cast<uint16_t>((m.partial_index & 0x03) << 11);
  if (m.units == LmsUnits::kMm) count_word |= 0x4000;
  p.push_back(static_cast<uint8_t>(count_word & 0xFF));
  p.push_back(static_cast<uint8_t>(count_word >> 8));
  for (const uint16_t v : m.values) {
    p.push_back(static_cast<uint8_t>(v & 0xFF));
    p.push_back(static_cast<uint8_t>(v >> 8));
  }
  p.push_back(m.status);
  return p;
}

}  // namespace parkmap::lms
