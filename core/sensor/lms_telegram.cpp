#include "core/sensor/lms_telegram.h"

#include <stdexcept>
#include <string>

#include "core/sensor/lms_crc.h"
#include "core/sensor/lms_protocol.h"

namespace parkmap::lms {

std::vector<uint8_t> encode_telegram(uint8_t address, std::span<const uint8_t> payload) {
  if (payload.empty() || payload.size() > kMaxPayload) {
    throw std::invalid_argument("LMS telegram payload must have 1.." + std::to_string(kMaxPayload) +
                                " bytes, got " + std::to_string(payload.size()));
  }
  std::vector<uint8_t> frame;
  frame.reserve(kHeaderBytes + payload.size() + kCrcBytes);
  frame.push_back(kStx);
  frame.push_back(address);
  frame.push_back(static_cast<uint8_t>(payload.size() & 0xFF));
  frame.push_back(static_cast<uint8_t>(payload.size() >> 8));
  frame.insert(frame.end(), payload.begin(), payload.end());
  const uint16_t crc = crc16(frame);
  frame.push_back(static_cast<uint8_t>(crc & 0xFF));
  frame.push_back(static_cast<uint8_t>(crc >> 8));
  return frame;
}

bool decode_single_telegram(std::span<const uint8_t> frame, Telegram& out, std::string& error) {
  if (frame.size() < kHeaderBytes + 1 + kCrcBytes) {
    error = "telegram too short (" + std::to_string(frame.size()) + " bytes, expected at least 7)";
    return false;
  }
  if (frame[0] != kStx) {
    error = "telegram does not start with STX 0x02";
    return false;
  }
  const size_t length = frame[2] | (static_cast<size_t>(frame[3]) << 8);
  if (length == 0 || length > kMaxPayload) {
    error = "length field " + std::to_string(length) + " outside 1.." + std::to_string(kMaxPayload);
    return false;
  }
  if (frame.size() != kHeaderBytes + length + kCrcBytes) {
    error = "length field says " + std::to_string(kHeaderBytes + length + kCrcBytes) +
            " bytes, telegram has " + std::to_string(frame.size());
    return false;
  }
  const uint16_t want = crc16(frame.first(kHeaderBytes + length));
  const uint16_t got =
      static_cast<uint16_t>(frame[kHeaderBytes + length] | (frame[kHeaderBytes + length + 1] << 8));
  if (want != got) {
    error = "CRC mismatch";
    return false;
  }
  out.address = frame[1];
  out.payload.assign(frame.begin() + kHeaderBytes, frame.begin() + kHeaderBytes + length);
  return true;
}

}  // namespace parkmap::lms
