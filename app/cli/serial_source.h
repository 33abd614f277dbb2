#pragma once
// A live SICK LMS 2xx on a serial port as a ScanSource, for `parkmap run --port` and
// `parkmap record` (POSIX termios; no Qt). next() runs the connection (core/sensor
// lms_connection.h) until a scan arrives: handshake at 9600, switch to the target baud,
// continuous output, reconnect with backoff on silence or port errors.
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "core/io/native_log_writer.h"
#include "core/io/scan_source.h"
#include "core/sensor/lms_connection.h"
#include "core/sensor/lms_options.h"

namespace parkmap::cli {

struct SerialSourceOptions {
  std::string port;           // e.g. /dev/ttyUSB0
  lms::LmsOptions lms;        // baud, variant, units, timeouts
  int odometry_udp_port = 0;  // > 0: attach "ODOM t x y theta" datagrams from this port
  // Returns true to end the stream (e.g. after SIGINT); next() then returns nullopt.
  std::function<bool()> should_stop;
  NativeLogWriter* recorder = nullptr;  // every telegram, session and odometry line
  std::ostream* log = nullptr;          // connection state and errors, one line each
};

class SerialScanSource;

// Opens the port lazily in next(). connect_attempts in options.lms limits the attempts before
// the first stream (then next() throws IoError with the last error, naming the port); once
// streaming, it reconnects for ever.
std::unique_ptr<SerialScanSource> open_serial_source(const SerialSourceOptions& options);

class SerialScanSource final : public ScanSource {
 public:
  explicit SerialScanSource(const SerialSourceOptions& options);
  ~SerialScanSource() override;

  std::optional<ScanRecord> next() override;
  const ReadStats& stats() const override { return stats_; }
  std::string name() const override { return options_.port; }

  // Ends continuous output and closes the port.
  void stop();
  const lms::LmsConnectionStats& connection_stats() const;
  lms::LmsState state() const;
  // Seconds since the first scan arrived (0 before).
  double streaming_s() const;

 private:
  struct Impl;
  SerialSourceOptions options_;
  ReadStats stats_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace parkmap::cli
