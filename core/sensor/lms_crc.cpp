#include "core/sensor/lms_crc.h"

namespace parkmap::lms {

uint16_t crc16(std::span<const uint8_t> bytes) {
  constexpr uint16_t kPolynomial = 0x8005;
  uint16_t crc = 0;
  uint8_t previous = 0;
  for (const uint8_t current : bytes) {
    // Shift first, then fold in the byte pair (previous, current): SICK's algorithm, which is
    // not the textbook CRC-16 (the pair overlaps from one step to the next).
    const bool carry = (crc & 0x8000) != 0;
    crc = static_cast<uint16_t>((crc & 0x7FFF) << 1);
    if (carry) crc ^= kPolynomial;
    crc ^= static_cast<uint16_t>(current | (previous << 8));
    previous = current;
  }
  return crc;
}

}  // namespace parkmap::lms
