#pragma once
// Measured values (reply 0xB0) of an LMS 2xx: the count word, 2-byte values, status byte.
// Count word (little-endian): bits 0-9 number of values; bits 11-12 partial-scan index of an
// interlaced scan (offset 0, 0.25, 0.5, 0.75 deg); bit 13 set for a partial scan; bits 14-15
// units (00 cm, 01 mm). Each value carries the range in its low bits (the range mask of the
// measuring mode) and field/reflector flags above. The top nine codes of the mask (8183..8191
// in the 8/80 m modes) are error codes (dazzle, no return, ...) and mean "invalid beam".
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/sensor/lms_telegram.h"

namespace parkmap::lms {

enum class LmsUnits : uint8_t { kCm = 0, kMm = 1 };

inline double unit_m(LmsUnits u) { return u == LmsUnits::kMm ? 0.001 : 0.01; }
inline const char* units_name(LmsUnits u) { return u == LmsUnits::kMm ? "mm" : "cm"; }

// Measuring modes (configuration byte 5). Only the range mask matters for decoding.
inline constexpr uint8_t kMeasuringMode8m80mFieldsDazzle = 0x00;  // 13-bit range
inline constexpr uint8_t kMeasuringMode8m80mReflector = 0x01;     // 13-bit range
inline constexpr uint8_t kMeasuringMode8m80mFieldsABC = 0x02;     // 13-bit range
inline constexpr uint8_t kMeasuringMode16mReflector = 0x03;       // 14-bit range
inline constexpr uint8_t kMeasuringMode16mFieldsAB = 0x04;        // 14-bit range
inline constexpr uint8_t kMeasuringMode32mReflector = 0x05;       // 15-bit range
inline constexpr uint8_t kMeasuringMode32mFieldA = 0x06;          // 15-bit range
inline constexpr uint8_t kMeasuringMode32mImmediate = 0x0F;       // 16-bit range

// Range bits of a value in the given measuring mode (0x1FFF for the 8/80 m modes).
uint16_t range_mask(uint8_t measuring_mode);
// First error code of the mode: mask - 8 (8183 in the 8/80 m modes).
inline uint16_t first_error_code(uint8_t measuring_mode) {
  return static_cast<uint16_t>(range_mask(measuring_mode) - 8);
}
// The code the simulator sends for "no return" (the mask itself, 8191).
inline uint16_t no_return_code(uint8_t measuring_mode) { return range_mask(measuring_mode); }

struct MeasuredValues {
  LmsUnits units = LmsUnits::kCm;
  bool partial = false;
  int partial_index = 0;         // 0..3: offset partial_index * 0.25 deg
  std::vector<uint16_t> values;  // raw 16-bit values including flag bits
  uint8_t status = 0;            // the reply's status byte
};

// Parses a 0xB0 telegram. The data may carry extra bytes between the values and the status
// byte (scan/telegram indices some configurations add); they are ignored. Returns nullopt and
// says why in `error` for another command, a short telegram or an invalid count word.
std::optional<MeasuredValues> parse_measured_values(const Telegram& t, std::string& error);

// The 0xB0 payload for `m` (command, count word, values, status), as a scanner sends it.
std::vector<uint8_t> build_measured_values_payload(const MeasuredValues& m);

}  // namespace parkmap::lms
