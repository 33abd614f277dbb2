#pragma once
// Streaming decoder of LMS 2xx telegrams: bytes in any chunking -> complete telegrams, ACK and
// NAK bytes. Garbage is skipped by resynchronising on STX followed by the expected address;
// a frame with a bad CRC is dropped and counted, never delivered, and scanning restarts one
// byte after its STX so a real frame hidden behind a corrupted one is still found.
// Not thread-safe; one instance per byte stream.
#include <cstdint>
#include <span>
#include <vector>

#include "core/sensor/lms_telegram.h"

namespace parkmap::lms {

struct DecoderStats {
  int64_t bytes = 0;          // bytes fed
  int64_t telegrams = 0;      // telegrams delivered
  int64_t crc_errors = 0;     // candidate frames dropped for a CRC mismatch
  int64_t bad_lengths = 0;    // candidate frames dropped for an impossible length or command
  int64_t garbage_bytes = 0;  // bytes outside frames other than ACK/NAK
  int64_t acks = 0;
  int64_t naks = 0;
};

struct DecodedItem {
  enum class Kind { kTelegram, kAck, kNak };
  Kind kind = Kind::kTelegram;
  Telegram telegram;          // kTelegram only
  std::vector<uint8_t> raw;   // kTelegram only: the frame exactly as received
  int64_t stream_offset = 0;  // offset of the item's first byte in the whole stream
};

class TelegramDecoder {
 public:
  // `address` is the address byte expected after STX (0x80 on the host side, 0x00 on the
  // device side). Replies (address 0x80) must carry a command byte with bit 7 set, requests
  // one with bit 7 clear; other candidates are treated as garbage.
  explicit TelegramDecoder(uint8_t address);

  // Appends `bytes` and appends every item completed by them to `out`, in stream order.
  void feed(std::span<const uint8_t> bytes, std::vector<DecodedItem>& out);
  // Call when the line has been idle (no bytes for a while): a pending candidate frame that is
  // still waiting for bytes is given up (its STX treated as garbage) and the rest rescanned, so
  // a corrupted length field cannot hold back the frames behind it.
  void flush_idle(std::vector<DecodedItem>& out);
  // Forgets buffered bytes (e.g. after a baud change); statistics are kept.
  void reset();

  const DecoderStats& stats() const { return stats_; }
  size_t buffered() const { return buffer_.size() - pos_; }

 private:
  void scan(std::vector<DecodedItem>& out, bool give_up_pending);
  void outside_byte(uint8_t b, std::vector<DecodedItem>& out);

  uint8_t address_;
  std::vector<uint8_t> buffer_;
  size_t pos_ = 0;             // first unconsumed byte in buffer_
  int64_t buffer_offset_ = 0;  // stream offset of buffer_[0]
  DecoderStats stats_;
};

}  // namespace parkmap::lms
