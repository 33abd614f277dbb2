#include "app/lms_sim/lms_sim_server.h"

#include <poll.h>

#include <algorithm>
#include <chrono>
#include <thread>

namespace parkmap::lms_sim {

namespace {

lms::LmsDeviceSettings device_settings(const LmsSimOptions& o) {
  lms::LmsDeviceSettings s;
  s.variant = o.variant;
  return s;
}

}  // namespace

LmsSimServer::LmsSimServer(SimPort port, std::vector<LaserScan> scans, const LmsSimOptions& options,
                           std::function<void(const std::string&)> log)
    : port_(std::move(port)),
      scans_(std::move(scans)),
      options_(options),
      log_(std::move(log)),
      device_(device_settings(options)),
      rng_(options.seed) {
  device_.refuse_request = [this](const lms::Telegram&) {
    if (options_.nak_rate <= 0.0) return false;
    if (std::uniform_real_distribution<double>(0.0, 1.0)(rng_) >= options_.nak_rate) return false;
    ++naks_;
    return true;
  };
}

double LmsSimServer::now() const {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

LmsSimStats LmsSimServer::stats() const {
  return LmsSimStats{requests_, scans_sent_, telegrams_sent_, corrupted_, dropped_,
                     garbage_,  naks_,       disconnects_,    mismatch_};
}

bool LmsSimServer::rates_match(int device_baud) const {
  if (!options_.emulate_baud || !port_.is_pty()) return true;
  const int host = port_.host_baud();
  return host == 0 || host == device_baud;
}

void LmsSimServer::send(std::vector<uint8_t> bytes, bool is_telegram, int device_baud) {
  if (!rates_match(device_baud)) {
    // Bits sampled at the wrong rate: the host receives noise.
    for (auto& b : bytes) b = static_cast<uint8_t>(rng_());
    mismatch_ += static_cast<int64_t>(bytes.size());
  }
  port_.write_some(bytes);
  if (is_telegram) ++telegrams_sent_;
}

void LmsSimServer::service_input(double t) {
  (void)t;
  std::vector<uint8_t> in;
  port_.read_some(in);
  if (in.empty()) return;
  if (offline_until_ >= 0.0) return;  // powered off: nothing listens
  const int baud = device_.baud();
  if (!rates_match(baud)) {
    mismatch_ += static_cast<int64_t>(in.size());
    return;
  }
  const auto response = device_.receive(in);
  requests_ = device_.requests();
  // The reply goes out at the old rate; a baud switch takes effect after it.
  send(response.bytes, false, baud);
  if (response.new_baud) {
    port_.set_device_baud(*response.new_baud);
    say("device switched to " + std::to_string(*response.new_baud) + " baud");
  }
}

void LmsSimServer::stream(double t) {
  if (offline_until_ >= 0.0 || !device_.streaming()) {
    if (was_streaming_ && offline_until_ < 0.0) say("continuous output stopped");
    was_streaming_ = false;
    return;
  }
  if (!was_streaming_) {
    was_streaming_ = true;
    next_scan_t_ = t;
    if (streaming_since_ < 0.0) streaming_since_ = t;
    say("continuous output at " + std::to_string(device_.baud()) + " baud, variant " +
        device_.variant().to_string() + ", " + lms::units_name(device_.config().units()));
  }
  if (t < next_scan_t_) return;
  if (next_scan_ >= scans_.size()) {
    if (!options_.loop) return;
    next_scan_ = 0;
  }
  std::uniform_real_distribution<double> u(0.0, 1.0);
  size_t bytes_out = 0;
  for (auto frame : device_.scan_telegrams(scans_[next_scan_], options_.interlaced)) {
    if (options_.drop_rate > 0.0 && u(rng_) < options_.drop_rate) {
      ++dropped_;
      continue;
    }
    if (options_.corrupt_rate > 0.0 && u(rng_) < options_.corrupt_rate) {
      frame[rng_() % frame.size()] ^= static_cast<uint8_t>(1u << (rng_() % 8));
      ++corrupted_;
    }
    if (options_.garbage_rate > 0.0 && u(rng_) < options_.garbage_rate) {
      std::vector<uint8_t> junk(1 + rng_() % 32);
      for (auto& b : junk) b = static_cast<uint8_t>(rng_());
      bytes_out += junk.size();
      send(std::move(junk), false, device_.baud());
      ++garbage_;
    }
    bytes_out += frame.size();
    send(std::move(frame), true, device_.baud());
  }
  ++next_scan_;
  ++scans_sent_;
  // The real rate of the variant, or slower when the line cannot carry it (8N1: 10 bits/byte).
  const double period = std::max(1.0 / device_.variant().scan_rate_hz(),
                                 static_cast<double>(bytes_out) * 10.0 / device_.baud());
  next_scan_t_ += period;
  if (next_scan_t_ < t - period) next_scan_t_ = t;  // after a stall, do not burst
}

void LmsSimServer::handle_disconnect(double t) {
  if (offline_until_ >= 0.0) {
    if (t < offline_until_) return;
    offline_until_ = -1.0;
    if (options_.disconnect_mode == DisconnectMode::kUnplug) {
      port_.replug();
      say("plugged in again: pty " + port_.host_path());
    } else {
      say("powered on again (9600 baud, not streaming)");
    }
    return;
  }
  if (options_.disconnect_after_s < 0.0 || streaming_since_ < 0.0 ||
      t - streaming_since_ < options_.disconnect_after_s) {
    return;
  }
  ++disconnects_;
  streaming_since_ = -1.0;
  was_streaming_ = false;
  offline_until_ = t + options_.offline_s;
  device_.power_cycle();
  if (options_.disconnect_mode == DisconnectMode::kUnplug) {
    port_.unplug();
    say("unplugged for " + std::to_string(options_.offline_s) + " s");
  } else {
    say("power lost for " + std::to_string(options_.offline_s) + " s");
  }
}

void LmsSimServer::run(const std::atomic<bool>& stop) {
  t0_ = now();
  while (!stop.load()) {
    const double t = now();
    handle_disconnect(t);
    if (!port_.plugged()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    int timeout_ms = 5;
    if (device_.streaming() && offline_until_ < 0.0) {
      timeout_ms = std::clamp(static_cast<int>((next_scan_t_ - t) * 1000.0), 0, 5);
    }
    pollfd pfd{port_.fd(), POLLIN, 0};
    const int ready = ::poll(&pfd, 1, timeout_ms);
    if (ready > 0 && (pfd.revents & (POLLHUP | POLLERR)) && !(pfd.revents & POLLIN)) {
      // Nobody has the other end open: wait instead of spinning.
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    service_input(now());
    stream(now());
  }
}

}  // namespace parkmap::lms_sim
