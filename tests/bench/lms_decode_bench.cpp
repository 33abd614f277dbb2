// LMS 2xx decoding speed: CRC alone, framing (TelegramDecoder), and the whole path to
// LaserScans (framing + 0xB0 parsing + interlaced assembly), in bytes per second.
#include <benchmark/benchmark.h>

#include <random>

#include "core/sensor/lms_crc.h"
#include "core/sensor/lms_decoder.h"
#include "core/sensor/lms_device.h"
#include "core/sensor/lms_protocol.h"
#include "core/sensor/lms_scan_decoder.h"

namespace parkmap::lms {
namespace {

// `scans` scans of 180 x 0.5 deg as a device streams them, optionally as interlaced partials.
std::vector<uint8_t> stream(int scans, bool interlaced, double corrupt_rate = 0.0) {
  LmsDevice dev;
  LaserScan s;
  s.angle_min_rad = -kPi / 2;
  s.angle_increment_rad = kPi / 360;
  s.max_range_m = 80.0;
  std::mt19937 rng(5);
  std::vector<uint8_t> out;
  for (int k = 0; k < scans; ++k) {
    s.ranges_m.clear();
    for (int i = 0; i < 361; ++i)
      s.ranges_m.push_back(1.0f + static_cast<float>(rng() % 5000) * 0.01f);
    s.mark_valid_by_range();
    for (auto f : dev.scan_telegrams(s, interlaced)) {
      if (corrupt_rate > 0 && (rng() % 10000) < corrupt_rate * 10000) f[rng() % f.size()] ^= 0x10;
      out.insert(out.end(), f.begin(), f.end());
    }
  }
  return out;
}

void BM_Crc16(benchmark::State& state) {
  const auto bytes = stream(10, false);
  for (auto _ : state) benchmark::DoNotOptimize(crc16(bytes));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes.size()));
}
BENCHMARK(BM_Crc16);

void BM_Framing(benchmark::State& state) {
  const auto bytes = stream(200, false);
  std::vector<DecodedItem> items;
  for (auto _ : state) {
    TelegramDecoder d(kAddressFromDevice);
    items.clear();
    for (size_t i = 0; i < bytes.size(); i += 512) {
      d.feed(std::span(bytes).subspan(i, std::min<size_t>(512, bytes.size() - i)), items);
    }
    benchmark::DoNotOptimize(items.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes.size()));
}
BENCHMARK(BM_Framing);

void BM_BytesToScans(benchmark::State& state) {
  const bool interlaced = state.range(0) != 0;
  const double corrupt = state.range(1) / 100.0;
  const auto bytes = stream(200, interlaced, corrupt);
  std::vector<DecodedItem> items;
  int64_t scans = 0;
  for (auto _ : state) {
    TelegramDecoder d(kAddressFromDevice);
    LmsScanDecoder sd({180, 50});
    items.clear();
    for (size_t i = 0; i < bytes.size(); i += 512) {
      d.feed(std::span(bytes).subspan(i, std::min<size_t>(512, bytes.size() - i)), items);
    }
    std::string error;
    for (const auto& it : items) {
      if (it.kind != DecodedItem::Kind::kTelegram) continue;
      if (auto s = sd.on_telegram(it.telegram, 0.0, error)) {
        benchmark::DoNotOptimize(s->ranges_m.data());
        ++scans;
      }
    }
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes.size()));
  state.counters["scans/s"] =
      benchmark::Counter(static_cast<double>(scans), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BytesToScans)->Args({0, 0})->Args({1, 0})->Args({0, 1});

}  // namespace
}  // namespace parkmap::lms
