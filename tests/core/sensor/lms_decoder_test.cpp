#include <gtest/gtest.h>

#include <random>
#include <set>

#include "core/sensor/lms_decoder.h"
#include "core/sensor/lms_protocol.h"

namespace parkmap::lms {
namespace {

using Bytes = std::vector<uint8_t>;
using Kind = DecodedItem::Kind;

Bytes reply(std::initializer_list<uint8_t> payload) {
  return encode_telegram(kAddressFromDevice, Bytes(payload));
}

Bytes concat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

std::vector<DecodedItem> feed_all(TelegramDecoder& d, const Bytes& bytes, size_t chunk) {
  std::vector<DecodedItem> out;
  for (size_t i = 0; i < bytes.size(); i += chunk) {
    const size_t n = std::min(chunk, bytes.size() - i);
    d.feed(std::span(bytes).subspan(i, n), out);
  }
  return out;
}

TEST(LmsDecoder, AckThenReplyInAnyChunking) {
  const Bytes a0 = reply({0xA0, 0x00, 0x10});
  const Bytes b1 = reply({0xB1, 1, 2, 3, 4, 0x00});
  const Bytes stream = concat({{kAck}, a0, {kAck}, b1});
  for (size_t chunk = 1; chunk <= stream.size(); ++chunk) {
    TelegramDecoder d(kAddressFromDevice);
    const auto items = feed_all(d, stream, chunk);
    ASSERT_EQ(items.size(), 4u) << "chunk " << chunk;
    EXPECT_EQ(items[0].kind, Kind::kAck);
    EXPECT_EQ(items[1].kind, Kind::kTelegram);
    EXPECT_EQ(items[1].raw, a0);
    EXPECT_EQ(items[1].telegram.command(), 0xA0);
    EXPECT_EQ(items[1].stream_offset, 1);
    EXPECT_EQ(items[2].kind, Kind::kAck);
    EXPECT_EQ(items[3].raw, b1);
    EXPECT_EQ(items[3].stream_offset, static_cast<int64_t>(2 + a0.size()));
    EXPECT_EQ(d.stats().telegrams, 2);
    EXPECT_EQ(d.stats().acks, 2);
    EXPECT_EQ(d.stats().garbage_bytes, 0);
    EXPECT_EQ(d.stats().bytes, static_cast<int64_t>(stream.size()));
  }
}

TEST(LmsDecoder, GarbageIsSkippedAndCounted) {
  const Bytes a0 = reply({0xA0, 0x00, 0x10});
  // Garbage including a lone STX, STX + wrong address and an NAK byte.
  const Bytes garbage = {0x55, 0x02, 0x13, 0x02, 0x00, 0x02, 0x00, 0x20, kNak, 0xFF};
  TelegramDecoder d(kAddressFromDevice);
  const auto items = feed_all(d, concat({garbage, a0}), 3);
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[0].kind, Kind::kNak);
  EXPECT_EQ(items[1].raw, a0);
  EXPECT_EQ(items[1].stream_offset, static_cast<int64_t>(garbage.size()));
  EXPECT_EQ(d.stats().garbage_bytes, static_cast<int64_t>(garbage.size()) - 1);
  EXPECT_EQ(d.stats().naks, 1);
}

TEST(LmsDecoder, CrcFailureIsDroppedAndTheNextFrameFound) {
  const Bytes first = reply({0xB0, 3, 0, 1, 0, 2, 0, 3, 0, 0});
  const Bytes second = reply({0xB0, 3, 0, 4, 0, 5, 0, 6, 0, 0});
  Bytes corrupted = first;
  corrupted[6] ^= 0x40;  // a value byte
  TelegramDecoder d(kAddressFromDevice);
  const auto items = feed_all(d, concat({corrupted, second}), 5);
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0].raw, second);
  EXPECT_EQ(d.stats().crc_errors, 1);
}

TEST(LmsDecoder, FrameHiddenBehindACorruptedLengthIsRecovered) {
  // The first frame's length byte is corrupted to claim more bytes than it has, so the
  // candidate swallows the next frame; after its CRC fails the decoder rescans and finds it.
  const Bytes first = reply({0xA0, 0x00, 0x10});
  const Bytes second = reply({0xB1, 9, 8, 7, 0});
  const Bytes third = reply({0xBB, 1, 0xB4, 0, 0x32, 0, 0});
  Bytes corrupted = first;
  corrupted[2] = static_cast<uint8_t>(first.size() + second.size() - 6 + 2);
  TelegramDecoder d(kAddressFromDevice);
  const auto items = feed_all(d, concat({corrupted, second, third}), 7);
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[0].raw, second);
  EXPECT_EQ(items[1].raw, third);
  EXPECT_GE(d.stats().crc_errors, 1);
}

TEST(LmsDecoder, IdleFlushReleasesFramesHeldByABogusLength) {
  // A corrupted length that points beyond the end of the stream holds the real reply behind
  // it until the line is idle and the owner calls flush_idle().
  const Bytes reply_frame = reply({0xA0, 0x00, 0x10});
  const Bytes bogus = {0x02, 0x80, 0x00, 0x03, 0xB0};  // length 768, then nothing more
  TelegramDecoder d(kAddressFromDevice);
  std::vector<DecodedItem> items;
  d.feed(concat({bogus, reply_frame}), items);
  EXPECT_TRUE(items.empty());
  EXPECT_GT(d.buffered(), 0u);
  d.flush_idle(items);
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0].raw, reply_frame);
  EXPECT_EQ(d.buffered(), 0u);
}

TEST(LmsDecoder, ImpossibleLengthOrDirectionIsRejectedAtOnce) {
  const Bytes good = reply({0xA0, 0x00, 0x10});
  // Length 0, length > kMaxPayload, and a request command (bit 7 clear) from the device.
  const Bytes bad = {0x02, 0x80, 0x00, 0x00, 0x02, 0x80, 0xFF, 0x7F,
                     0xA0, 0x02, 0x80, 0x02, 0x00, 0x20, 0x25};
  TelegramDecoder d(kAddressFromDevice);
  const auto items = feed_all(d, concat({bad, good}), 64);
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0].raw, good);
  EXPECT_EQ(d.stats().bad_lengths, 3);
}

TEST(LmsDecoder, DeviceSideDecodesRequests) {
  const Bytes stop = {0x02, 0x00, 0x02, 0x00, 0x20, 0x25, 0x35, 0x08};
  TelegramDecoder d(kAddressToDevice);
  std::vector<DecodedItem> items;
  d.feed(stop, items);
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0].telegram.address, 0x00);
  EXPECT_EQ(items[0].telegram.command(), 0x20);
}

TEST(LmsDecoder, RandomCorruptionNeverDeliversABadFrame) {
  // 2000 frames with one random byte flipped in every tenth: every delivered frame is one of
  // the originals, and all clean frames arrive.
  std::mt19937 rng(7);
  std::vector<Bytes> frames;
  Bytes stream;
  int clean = 0;
  for (int i = 0; i < 2000; ++i) {
    Bytes payload = {0xB0, 4, 0};
    for (int k = 0; k < 8; ++k) payload.push_back(static_cast<uint8_t>(rng()));
    payload.push_back(0);
    Bytes f = encode_telegram(kAddressFromDevice, payload);
    frames.push_back(f);
    if (i % 10 == 3) {
      f[rng() % f.size()] ^= static_cast<uint8_t>(1u << (rng() % 8));
    } else {
      ++clean;
    }
    stream.insert(stream.end(), f.begin(), f.end());
  }
  TelegramDecoder d(kAddressFromDevice);
  auto items = feed_all(d, stream, 97);
  d.flush_idle(items);
  // Compared as strings: GCC 12 warns falsely on std::set<std::vector<uint8_t>>.
  std::set<std::string> originals;
  for (const auto& f : frames) originals.emplace(f.begin(), f.end());
  int delivered = 0;
  for (const auto& it : items) {
    if (it.kind != Kind::kTelegram) continue;
    ++delivered;
    EXPECT_TRUE(originals.count(std::string(it.raw.begin(), it.raw.end())));
  }
  EXPECT_GE(delivered, clean);
  EXPECT_LE(delivered, 2000);
  EXPECT_GE(d.stats().crc_errors + d.stats().bad_lengths, 1);
}

}  // namespace
}  // namespace parkmap::lms
