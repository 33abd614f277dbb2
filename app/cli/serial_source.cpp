#include "app/cli/serial_source.h"

#include <chrono>
#include <deque>
#include <thread>

#include "app/cli/posix_serial.h"
#include "app/cli/serial_odometry_udp.h"

namespace parkmap::cli {

namespace {

// Monotonic seconds anchored to the epoch: steady for timeouts, meaningful in recordings.
class HostClock {
 public:
  HostClock()
      : steady0_(std::chrono::steady_clock::now()),
        epoch0_(std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
                    .count()) {}
  double now() const {
    return epoch0_ +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - steady0_).count();
  }

 private:
  std::chrono::steady_clock::time_point steady0_;
  double epoch0_;
};

}  // namespace

struct SerialScanSource::Impl : lms::LmsListener {
  Impl(const SerialSourceOptions& o) : options(o), port(o.port), conn(port, *this, o.lms) {
    if (o.odometry_udp_port > 0) udp.emplace(o.odometry_udp_port);
  }

  void on_scan(const LaserScan& scan) override {
    if (first_scan_s < 0.0) first_scan_s = scan.t_s;
    ScanRecord rec;
    rec.scan = scan;
    rec.odometry = odometry;
    queue.push_back(std::move(rec));
  }
  void on_telegram(std::span<const uint8_t> raw, double t_s) override {
    if (options.recorder) options.recorder->telegram(t_s, raw);
  }
  void on_state(lms::LmsState s, const std::string& message) override {
    if (options.log)
      *options.log << "parkmap: " << options.port << ": " << message << "\n" << std::flush;
    if (s == lms::LmsState::kStreaming && options.recorder) {
      options.recorder->session(clock.now(),
                                NativeSession{conn.variant(), conn.units(), conn.measuring_mode(),
                                              conn.baud(), options.port});
      options.recorder->flush();
    }
  }
  void on_error(lms::LmsErrorKind kind, const std::string& message) override {
    last_error = message;
    if (options.log) {
      *options.log << "parkmap: " << lms::error_kind_name(kind) << ": " << message << "\n"
                   << std::flush;
    }
  }

  void pump() {
    std::vector<uint8_t> bytes;
    lms::TransportError error;
    if (port.is_open()) {
      if (!port.read_some(bytes, 10, error)) {
        conn.on_transport_error(error, clock.now());
      } else if (!bytes.empty()) {
        conn.on_bytes(bytes, clock.now());
      }
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (udp) {
      for (const auto& o : udp->poll()) {
        odometry = o;
        if (options.recorder) options.recorder->odometry(clock.now(), o.pose);
      }
    }
    conn.on_tick(clock.now());
    // Recordings are flushed about once a second, so an interrupted one loses little.
    if (options.recorder && clock.now() - last_flush_s > 1.0) {
      last_flush_s = clock.now();
      options.recorder->flush();
    }
  }

  SerialSourceOptions options;
  HostClock clock;
  PosixSerialPort port;
  lms::LmsConnection conn;
  std::optional<UdpOdometryReceiver> udp;
  std::optional<Odometry> odometry;
  std::deque<ScanRecord> queue;
  std::string last_error;
  double first_scan_s = -1.0;
  double last_flush_s = 0.0;
  bool started = false;
};

std::unique_ptr<SerialScanSource> open_serial_source(const SerialSourceOptions& options) {
  return std::make_unique<SerialScanSource>(options);
}

SerialScanSource::SerialScanSource(const SerialSourceOptions& options)
    : options_(options), impl_(std::make_unique<Impl>(options)) {}

SerialScanSource::~SerialScanSource() { stop(); }

std::optional<ScanRecord> SerialScanSource::next() {
  Impl& m = *impl_;
  if (!m.started) {
    m.started = true;
    m.conn.start(m.clock.now());
  }
  for (;;) {
    if (!m.queue.empty()) {
      ScanRecord rec = std::move(m.queue.front());
      m.queue.pop_front();
      ++stats_.records;
      stats_.skipped = m.conn.stats().crc_errors + m.conn.stats().bad_scans;
      return rec;
    }
    if (options_.should_stop && options_.should_stop()) {
      stop();
      return std::nullopt;
    }
    switch (m.conn.state()) {
      case lms::LmsState::kFailed:
        throw IoError(m.last_error.empty() ? "cannot connect to an LMS 2xx on " + options_.port
                                           : m.last_error);
      case lms::LmsState::kStopped:
        return std::nullopt;
      default:
        break;
    }
    m.pump();
  }
}

void SerialScanSource::stop() {
  if (impl_ && impl_->started && impl_->conn.state() != lms::LmsState::kStopped) {
    impl_->conn.stop(impl_->clock.now());
  }
}

const lms::LmsConnectionStats& SerialScanSource::connection_stats() const {
  return impl_->conn.stats();
}

lms::LmsState SerialScanSource::state() const { return impl_->conn.state(); }

double SerialScanSource::streaming_s() const {
  return impl_->first_scan_s < 0.0 ? 0.0 : impl_->clock.now() - impl_->first_scan_s;
}

}  // namespace parkmap::cli
