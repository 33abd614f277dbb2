#pragma once
// One LMS 2xx telegram (lms_protocol.h) and its wire encoding.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace parkmap::lms {

struct Telegram {
  uint8_t address = 0;           // 0x00 host -> scanner, 0x80 scanner -> host
  std::vector<uint8_t> payload;  // command byte, data and (replies only) the status byte

  uint8_t command() const { return payload.empty() ? 0 : payload[0]; }
  // Data after the command byte; for replies the last byte is the status byte.
  std::span<const uint8_t> data() const {
    return payload.empty() ? std::span<const uint8_t>() : std::span(payload).subspan(1);
  }
};

// STX, address, little-endian length, payload, little-endian CRC. The payload must not be
// empty and at most kMaxPayload bytes (throws std::invalid_argument otherwise).
std::vector<uint8_t> encode_telegram(uint8_t address, std::span<const uint8_t> payload);
inline std::vector<uint8_t> encode_telegram(const Telegram& t) {
  return encode_telegram(t.address, t.payload);
}

// Parses exactly one complete frame (e.g. a line of a native log). Returns false and says why
// in `error` when the bytes are not one well-formed telegram with a matching CRC.
bool decode_single_telegram(std::span<const uint8_t> frame, Telegram& out, std::string& error);

}  // namespace parkmap::lms
