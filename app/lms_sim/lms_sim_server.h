#pragma once
// parkmap-lms-sim's engine: an emulated LMS 2xx (core/sensor/lms_device.h) on a SimPort,
// answering requests, switching baud, streaming `scans` in continuous mode at the variant's
// real rate (and no faster than the baud rate allows), and injecting faults. On a pty the
// host's rate is read from the line: when it differs from the device's, both directions are
// garbled, as on a real cable.
#include <atomic>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "app/lms_sim/lms_sim_options.h"
#include "app/lms_sim/sim_port.h"
#include "core/scan/laser_scan.h"
#include "core/sensor/lms_device.h"

namespace parkmap::lms_sim {

struct LmsSimStats {
  int64_t requests = 0;
  int64_t scans_sent = 0;  // scans whose telegrams went out (maybe faulty)
  int64_t telegrams_sent = 0;
  int64_t corrupted = 0;
  int64_t dropped = 0;
  int64_t garbage_bursts = 0;
  int64_t naks = 0;
  int64_t disconnects = 0;
  int64_t baud_mismatch_bytes = 0;  // bytes garbled because host and device rates differed
};

class LmsSimServer {
 public:
  // `scans` must not be empty. `log` (may be null) receives one line per notable event.
  LmsSimServer(SimPort port, std::vector<LaserScan> scans, const LmsSimOptions& options,
               std::function<void(const std::string&)> log = nullptr);

  // Serves until `stop` becomes true (checked every few milliseconds).
  void run(const std::atomic<bool>& stop);

  const SimPort& port() const { return port_; }
  // Thread-safe snapshot counters (updated by run()).
  LmsSimStats stats() const;

 private:
  double now() const;
  void service_input(double t);
  void stream(double t);
  void handle_disconnect(double t);
  void send(std::vector<uint8_t> bytes, bool is_telegram, int device_baud);
  bool rates_match(int device_baud) const;
  void say(const std::string& s) const {
    if (log_) log_(s);
  }

  SimPort port_;
  std::vector<LaserScan> scans_;
  LmsSimOptions options_;
  std::function<void(const std::string&)> log_;
  lms::LmsDevice device_;
  std::mt19937_64 rng_;
  size_t next_scan_ = 0;
  double next_scan_t_ = 0.0;
  double streaming_since_ = -1.0;
  double offline_until_ = -1.0;
  bool disconnected_once_ = false;
  bool was_streaming_ = false;
  int last_host_baud_ = 0;
  double t0_ = 0.0;
  std::atomic<int64_t> requests_{0}, scans_sent_{0}, telegrams_sent_{0}, corrupted_{0}, dropped_{0},
      garbage_{0}, naks_{0}, disconnects_{0}, mismatch_{0};
};

}  // namespace parkmap::lms_sim
