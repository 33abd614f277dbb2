#pragma once
// An in-memory serial line between an LmsConnection and an emulated LmsDevice, with a fake
// clock: bytes only make sense when both ends run at the same baud (otherwise the receiver
// sees noise), the device can go offline, and the host port can fail to open.
#include <functional>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/sensor/lms_connection.h"
#include "core/sensor/lms_device.h"

namespace parkmap::lms::test {

class FakeLink : public LmsTransport {
 public:
  LmsDevice device;
  bool device_online = true;
  std::optional<TransportError> open_error;            // open() fails with this
  std::set<int> adapter_cannot;                        // host rates the adapter silently ignores
  std::function<void(std::vector<uint8_t>&)> corrupt;  // applied to each device frame
  std::vector<uint8_t> to_host;
  int opens = 0;
  bool is_open = false;

  bool open(int baud, TransportError& e) override {
    ++opens;
    if (open_error) {
      e = *open_error;
      return false;
    }
    is_open = true;
    to_host.clear();
    set_rate(baud);
    return true;
  }
  void close() override { is_open = false; }
  bool set_baud(int baud, TransportError&) override {
    set_rate(baud);
    return true;
  }
  bool write(std::span<const uint8_t> bytes, TransportError&) override {
    if (!device_online || line_rate_ != device.baud()) return true;  // the device hears noise
    const int rate = device.baud();
    const auto r = device.receive(bytes);
    from_device(r.bytes, rate);
    return true;
  }
  std::string name() const override { return "/dev/fake"; }

  // Bytes the device sends at `rate`; garbled when the host line runs at another rate.
  void from_device(std::vector<uint8_t> bytes, int rate) {
    if (!is_open || !device_online) return;
    if (rate != line_rate_) {
      for (auto& b : bytes) b = static_cast<uint8_t>((b * 37 + 11) | 0x01);  // never STX
    }
    to_host.insert(to_host.end(), bytes.begin(), bytes.end());
  }

 private:
  void set_rate(int baud) { line_rate_ = adapter_cannot.count(baud) ? line_rate_ : baud; }
  int line_rate_ = 9600;
};

// Runs a connection against the fake link in 5 ms steps, streaming `source` scans at the
// variant's rate while the device is in continuous mode.
class Harness : public LmsListener {
 public:
  explicit Harness(const LmsOptions& options) : conn(link, *this, options) {}

  void on_scan(const LaserScan& s) override { scans.push_back(s); }
  void on_state(LmsState s, const std::string& m) override { states.emplace_back(s, m); }
  void on_error(LmsErrorKind k, const std::string& m) override { errors.emplace_back(k, m); }

  void run_for(double seconds) {
    const double end = now + seconds;
    while (now < end) step();
  }
  // Runs until `pred` holds or `limit` seconds pass; returns whether it held.
  bool run_until(const std::function<bool()>& pred, double limit) {
    const double end = now + limit;
    while (now < end) {
      if (pred()) return true;
      step();
    }
    return pred();
  }
  void step() {
    now += 0.005;
    if (link.device_online && link.device.streaming() && !source.empty() && now >= next_scan_t) {
      for (auto f : link.device.scan_telegrams(source[sent % source.size()], interlaced)) {
        if (link.corrupt) link.corrupt(f);
        link.from_device(f, link.device.baud());
      }
      ++sent;
      next_scan_t = now + 1.0 / link.device.variant().scan_rate_hz();
    }
    if (!link.to_host.empty()) {
      std::vector<uint8_t> bytes;
      bytes.swap(link.to_host);
      conn.on_bytes(bytes, now);
    }
    conn.on_tick(now);
  }
  bool saw_error(LmsErrorKind k) const {
    for (const auto& e : errors) {
      if (e.first == k) return true;
    }
    return false;
  }

  FakeLink link;
  LmsConnection conn;
  double now = 0.0;
  std::vector<LaserScan> source;
  bool interlaced = false;
  size_t sent = 0;
  double next_scan_t = 0.0;
  std::vector<LaserScan> scans;
  std::vector<std::pair<LmsState, std::string>> states;
  std::vector<std::pair<LmsErrorKind, std::string>> errors;
};

// Scans of the variant's geometry with ranges on the unit grid (so they survive encoding).
inline std::vector<LaserScan> grid_scans(const LmsVariant& v, LmsUnits units, int count) {
  std::vector<LaserScan> out;
  const double unit = units == LmsUnits::kMm ? 0.001 : 0.01;
  for (int k = 0; k < count; ++k) {
    LaserScan s;
    s.angle_min_rad = v.angle_min_rad();
    s.angle_increment_rad = v.resolution_rad();
    s.max_range_m = 8183 * unit;
    for (int i = 0; i < v.beam_count(); ++i) {
      const int code = 50 + (i * 37 + k * 101) % 7000;
      s.ranges_m.push_back(static_cast<float>(code * unit));
    }
    s.mark_valid_by_range();
    if (k % 3 == 0) s.valid[static_cast<size_t>(k % v.beam_count())] = 0;
    out.push_back(std::move(s));
  }
  return out;
}

// Whether `got` carries the same beams as `want` (geometry, validity, ranges to 0.1 unit).
inline bool same_scan(const LaserScan& got, const LaserScan& want, double unit) {
  if (got.size() != want.size()) return false;
  if (std::abs(got.angle_min_rad - want.angle_min_rad) > 1e-9) return false;
  if (std::abs(got.angle_increment_rad - want.angle_increment_rad) > 1e-9) return false;
  for (int i = 0; i < got.size(); ++i) {
    if (got.is_valid(i) != want.is_valid(i)) return false;
    if (want.is_valid(i) && std::abs(got.ranges_m[i] - want.ranges_m[i]) > 0.1 * unit) return false;
  }
  return true;
}

}  // namespace parkmap::lms::test
