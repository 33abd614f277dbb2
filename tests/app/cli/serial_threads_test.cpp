// The CLI's live serial source (app/cli/serial_source.h, POSIX termios, no Qt) against the
// emulated scanner (app/lms_sim) serving a pseudo-terminal from a second thread of the same
// process, while the test thread reads the simulator's counters. This is the threaded serial
// path ThreadSanitizer checks without Qt (scripts/test-sanitizers tsan): the Qt tests cannot be
// checked meaningfully against Debian's uninstrumented Qt (docs/reliability.md).
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>
#include <vector>

#include "app/cli/serial_source.h"
#include "app/lms_sim/lms_sim_server.h"
#include "core/sensor/lms_variant.h"

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Scan k has range (1 m + k cm + (i mod 50) cm) at beam i: whole centimetres, so the device's
// cm units carry them exactly, and every scan of the log differs from the others.
std::vector<LaserScan> grid_log(const lms::LmsVariant& v, int scans) {
  std::vector<LaserScan> out;
  for (int k = 0; k < scans; ++k) {
    LaserScan s;
    s.angle_min_rad = v.angle_min_rad();
    s.angle_increment_rad = v.resolution_rad();
    s.max_range_m = 81.83;
    s.t_s = k / v.scan_rate_hz();
    for (int i = 0; i < v.beam_count(); ++i) s.ranges_m.push_back((100 + k + i % 50) / 100.0f);
    s.mark_valid_by_range();
    out.push_back(std::move(s));
  }
  return out;
}

// Index of the log scan with these ranges (to 5 mm), or -1.
int find_in(const std::vector<LaserScan>& log, const LaserScan& s) {
  for (size_t k = 0; k < log.size(); ++k) {
    if (log[k].size() != s.size()) continue;
    bool same = true;
    for (int i = 0; i < s.size() && same; ++i)
      same = s.is_valid(i) && std::abs(s.ranges_m[i] - log[k].ranges_m[i]) < 0.005f;
    if (same) return static_cast<int>(k);
  }
  return -1;
}

// The simulator on its own thread for the lifetime of this object.
class SimThread {
 public:
  SimThread(std::vector<LaserScan> scans, const lms_sim::LmsSimOptions& options,
            const std::string& link)
      : server_(lms_sim::SimPort::open_pty(link), std::move(scans), options),
        thread_([this] { server_.run(stop_); }) {}
  ~SimThread() {
    stop_ = true;
    thread_.join();
  }
  SimThread(const SimThread&) = delete;
  SimThread& operator=(const SimThread&) = delete;
  const lms_sim::LmsSimServer& server() const { return server_; }

 private:
  std::atomic<bool> stop_{false};
  lms_sim::LmsSimServer server_;
  std::thread thread_;
};

SerialSourceOptions source_options(const std::string& port, const lms::LmsVariant& v,
                                   Clock::time_point deadline) {
  SerialSourceOptions o;
  o.port = port;
  o.lms.baud = 500000;
  o.lms.angle_deg = v.angle_deg;
  o.lms.resolution_cdeg = v.resolution_cdeg;
  o.lms.reply_timeout_s = 0.1;
  o.lms.silence_timeout_s = 0.3;
  o.lms.connect_attempts = 5;
  o.should_stop = [deadline] { return Clock::now() > deadline; };
  return o;
}

TEST(SerialThreads, ScansFromTheSimulatorThreadArriveWholeAndInOrder) {
  const lms::LmsVariant v{180, 100};
  const auto log = grid_log(v, 20);
  lms_sim::LmsSimOptions so;
  so.variant = v;
  SimThread sim(log, so, "");
  SerialScanSource src(
      source_options(sim.server().port().host_path(), v, Clock::now() + std::chrono::seconds(20)));
  std::vector<int> got;
  int64_t sent_seen = 0;
  while (got.size() < 40) {
    auto rec = src.next();
    ASSERT_TRUE(rec) << "the stream ended after " << got.size() << " scans";
    got.push_back(find_in(log, rec->scan));
    ASSERT_GE(got.back(), 0) << "scan " << got.size() - 1 << " is not one the simulator sent";
    // Read while the simulator thread writes them.
    const int64_t sent = sim.server().stats().scans_sent;
    EXPECT_GE(sent, sent_seen);
    sent_seen = sent;
  }
  src.stop();
  // The simulator loops over its 20 scans: consecutive scans follow each other modulo 20.
  for (size_t i = 1; i < got.size(); ++i) EXPECT_EQ(got[i], (got[i - 1] + 1) % 20) << i;
  EXPECT_GE(sent_seen, 39);
  EXPECT_EQ(src.connection_stats().crc_errors, 0);
}

TEST(SerialThreads, AnUnpluggedScannerIsReopenedAndTheStreamContinues) {
  const lms::LmsVariant v{180, 100};
  const auto log = grid_log(v, 10);
  const fs::path dir =
      fs::temp_directory_path() / ("parkmap-serial-threads-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  lms_sim::LmsSimOptions so;
  so.variant = v;
  so.disconnect_after_s = 0.5;
  so.offline_s = 0.5;
  so.disconnect_mode = lms_sim::DisconnectMode::kUnplug;
  {
    SimThread sim(log, so, (dir / "lms-link").string());
    SerialScanSource src(
        source_options((dir / "lms-link").string(), v, Clock::now() + std::chrono::seconds(30)));
    int after_reconnect = 0;
    while (after_reconnect < 10) {
      auto rec = src.next();
      ASSERT_TRUE(rec) << "no stream after the unplug; reconnects "
                       << src.connection_stats().reconnects;
      EXPECT_GE(find_in(log, rec->scan), 0);
      if (src.connection_stats().reconnects >= 1) ++after_reconnect;
    }
    src.stop();
    EXPECT_GE(sim.server().stats().disconnects, 1);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace parkmap::cli
