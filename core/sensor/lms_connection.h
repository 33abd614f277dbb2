#pragma once
// Host side of a live LMS 2xx link as a pure state machine over LmsTransport, driven by the
// owner's event loop: bytes as they arrive (on_bytes), a periodic tick (on_tick, at least
// every tick_s()), and the clock passed in (seconds, monotonic). The same machine serves the
// studio's QSerialPort source and the CLI's termios source, and is tested against LmsDevice.
//
// Handshake (each request: ACK + reply expected, repeated on NAK or timeout):
//   open at 9600 (after a loss: the last rate first) -> stop output (0x20 0x25), trying the
//   other rates when unanswered -> status 0x31 (is it an LMS?) -> installation mode with
//   password -> read configuration 0x74, write 0x77 when units or mode differ -> variant 0x3B
//   -> baud switch 0x20 0x4x, reopen at the new rate, check it answers -> continuous output
//   0x20 0x24 -> streaming. Silence while streaming, or a port error, closes the port and
//   reconnects after a backoff that doubles up to backoff_max_s.
// Not thread-safe: call everything from one thread.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/scan/laser_scan.h"
#include "core/sensor/lms_commands.h"
#include "core/sensor/lms_decoder.h"
#include "core/sensor/lms_options.h"
#include "core/sensor/lms_scan_decoder.h"
#include "core/sensor/lms_transport.h"

namespace parkmap::lms {

enum class LmsState {
  kIdle,         // not started
  kProbing,      // looking for the scanner (stop request at each baud rate)
  kConfiguring,  // status, installation mode, configuration, variant
  kSwitching,    // baud switch and check at the new rate
  kStarting,     // continuous output requested
  kStreaming,
  kBackoff,  // waiting to reconnect
  kFailed,   // gave up (connect_attempts exhausted)
  kStopped,
};
const char* state_name(LmsState s);

struct LmsConnectionStats {
  int64_t scans = 0;
  int64_t telegrams = 0;   // valid telegrams received
  int64_t crc_errors = 0;  // dropped frames (decoder)
  int64_t garbage_bytes = 0;
  int64_t bad_scans = 0;   // measured values that did not fit the variant
  int64_t naks = 0;        // NAKs received
  int64_t retries = 0;     // requests repeated after NAK or timeout
  int64_t reconnects = 0;  // times streaming resumed after being lost
  int64_t attempts = 0;    // connection attempts started
};

// What the connection reports. All callbacks run inside the connection's calls.
class LmsListener {
 public:
  virtual ~LmsListener() = default;
  virtual void on_scan(const LaserScan& /*scan*/) {}
  // Every valid telegram from the scanner, exactly as received, with its receive time.
  virtual void on_telegram(std::span<const uint8_t> /*raw*/, double /*t_s*/) {}
  virtual void on_state(LmsState /*state*/, const std::string& /*message*/) {}
  virtual void on_error(LmsErrorKind /*kind*/, const std::string& /*message*/) {}
};

class LmsConnection {
 public:
  LmsConnection(LmsTransport& transport, LmsListener& listener, const LmsOptions& options);

  void start(double now_s);
  // Best effort: stops continuous output, closes the port.
  void stop(double now_s);
  void on_bytes(std::span<const uint8_t> bytes, double now_s);
  // The owner saw the port fail (read error, device removed).
  void on_transport_error(const TransportError& error, double now_s);
  void on_tick(double now_s);
  // How often on_tick must be called at most (seconds).
  static constexpr double tick_s() { return 0.01; }

  LmsState state() const { return state_; }
  const LmsConnectionStats& stats() const { return stats_; }
  int baud() const { return baud_; }
  const LmsVariant& variant() const { return scan_decoder_.variant(); }
  uint8_t measuring_mode() const { return scan_decoder_.measuring_mode(); }
  LmsUnits units() const { return options_.units_mm ? LmsUnits::kMm : LmsUnits::kCm; }
  const std::string& software_version() const { return software_version_; }

 private:
  enum class Step {
    kProbe,
    kStatus,
    kInstall,
    kConfigRead,
    kConfigWrite,
    kVariant,
    kSwitchBaud,
    kVerifyBaud,
    kStart
  };

  void begin_attempt(double now_s);
  void open_at(int baud, double now_s);
  void send_step(Step step, double now_s);
  void resend(double now_s);
  void handle_items(std::vector<DecodedItem>& items, double now_s);
  void on_reply(const Telegram& t, double now_s);
  void step_timed_out(double now_s);
  void fail(LmsErrorKind kind, const std::string& message, double now_s);
  void set_state(LmsState s, const std::string& message);
  void go_streaming(double now_s);
  double transfer_s(size_t bytes) const { return static_cast<double>(bytes) * 10.0 / baud_; }
  std::vector<uint8_t> step_request(Step step) const;

  LmsTransport& transport_;
  LmsListener& listener_;
  LmsOptions options_;
  LmsVariant target_variant_;
  TelegramDecoder decoder_;
  LmsScanDecoder scan_decoder_;
  LmsConnectionStats stats_;

  LmsState state_ = LmsState::kIdle;
  Step step_ = Step::kProbe;
  bool open_ = false;
  int baud_ = kPowerOnBaud;
  int last_good_baud_ = 0;
  std::vector<int> probe_bauds_;
  size_t probe_index_ = 0;
  int64_t probe_bytes_ = 0;  // bytes received during this attempt's probing
  int64_t probe_telegrams_ = 0;
  int tries_ = 0;
  double deadline_s_ = 0.0;  // reply deadline, or reconnect time in kBackoff
  double last_byte_s_ = 0.0;
  double last_telegram_s_ = 0.0;
  double backoff_s_ = 0.0;
  bool ever_streamed_ = false;
  bool flushed_since_bytes_ = true;
  int64_t attempts_since_stream_ = 0;
  LmsConfig config_;
  std::string software_version_;
};

}  // namespace parkmap::lms
