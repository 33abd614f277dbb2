#include "core/sensor/lms_decoder.h"

#include "core/sensor/lms_crc.h"
#include "core/sensor/lms_protocol.h"

namespace parkmap::lms {

TelegramDecoder::TelegramDecoder(uint8_t address) : address_(address) {}

void TelegramDecoder::feed(std::span<const uint8_t> bytes, std::vector<DecodedItem>& out) {
  stats_.bytes += static_cast<int64_t>(bytes.size());
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
  scan(out, false);
}

void TelegramDecoder::flush_idle(std::vector<DecodedItem>& out) { scan(out, true); }

void TelegramDecoder::reset() {
  buffer_offset_ += static_cast<int64_t>(buffer_.size());
  buffer_.clear();
  pos_ = 0;
}

void TelegramDecoder::outside_byte(uint8_t b, std::vector<DecodedItem>& out) {
  const int64_t offset = buffer_offset_ + static_cast<int64_t>(pos_);
  if (b == kAck || b == kNak) {
    // ACK/NAK are single unframed bytes; they are only meaningful between frames, which is
    // exactly where this is called.
    DecodedItem item;
    item.kind = b == kAck ? DecodedItem::Kind::kAck : DecodedItem::Kind::kNak;
    item.stream_offset = offset;
    (b == kAck ? stats_.acks : stats_.naks)++;
    out.push_back(std::move(item));
  } else {
    ++stats_.garbage_bytes;
  }
}

void TelegramDecoder::scan(std::vector<DecodedItem>& out, bool give_up_pending) {
  const bool replies = (address_ & kReplyBit) != 0;
  while (pos_ < buffer_.size()) {
    const size_t avail = buffer_.size() - pos_;
    const uint8_t* p = buffer_.data() + pos_;
    if (p[0] != kStx) {
      outside_byte(p[0], out);
      ++pos_;
      continue;
    }
    // A candidate frame starts here; each check below either rejects it (skip the STX and
    // rescan from the next byte) or waits for more bytes.
    bool reject = false;
    bool wait = false;
    size_t frame_size = 0;
    if (avail < 2) {
      wait = true;
    } else if (p[1] != address_) {
      reject = true;
    } else if (avail < kHeaderBytes + 1) {
      wait = true;
    } else {
      const size_t length = p[2] | (static_cast<size_t>(p[3]) << 8);
      const bool reply_cmd = (p[4] & kReplyBit) != 0;
      if (length == 0 || length > kMaxPayload || reply_cmd != replies) {
        ++stats_.bad_lengths;
        reject = true;
      } else {
        frame_size = kHeaderBytes + length + kCrcBytes;
        if (avail < frame_size) {
          wait = true;
        } else {
          const uint16_t want = crc16({p, kHeaderBytes + length});
          const uint16_t got =
              static_cast<uint16_t>(p[kHeaderBytes + length] | (p[kHeaderBytes + length + 1] << 8));
          if (want != got) {
            ++stats_.crc_errors;
            reject = true;
          }
        }
      }
    }
    if (wait && give_up_pending) {
      // Give up only this first pending candidate; a later one may be a real frame in flight.
      wait = false;
      reject = true;
      give_up_pending = false;
    }
    if (wait) break;
    if (reject) {
      ++stats_.garbage_bytes;
      ++pos_;
      continue;
    }
    DecodedItem item;
    item.kind = DecodedItem::Kind::kTelegram;
    item.stream_offset = buffer_offset_ + static_cast<int64_t>(pos_);
    item.raw.assign(p, p + frame_size);
    item.telegram.address = p[1];
    item.telegram.payload.assign(p + kHeaderBytes, p + frame_size - kCrcBytes);
    ++stats_.telegrams;
    out.push_back(std::move(item));
    pos_ += frame_size;
  }
  // Compact once the consumed prefix dominates, keeping feed() amortised O(bytes).
  if (pos_ > 4096 && pos_ * 2 > buffer_.size()) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(pos_));
    buffer_offset_ += static_cast<int64_t>(pos_);
    pos_ = 0;
  }
  if (pos_ == buffer_.size() && pos_ > 0) {
    buffer_offset_ += static_cast<int64_t>(pos_);
    buffer_.clear();
    pos_ = 0;
  }
}

}  // namespace parkmap::lms
