#pragma once
// The studio's live SICK LMS 2xx: QSerialPort + the connection state machine
// (core/sensor/lms_connection.h: connect at 9600, stop output, status, installation mode,
// units, variant, baud switch, reopen, continuous output; timeouts, retries, reconnect with
// backoff on unplug or silence). Emits each scan with the latest odometry (loopback UDP, or
// none: laser-only), says what it is doing through state_changed / log_message, and can
// record the session to the native log. Single-threaded: call it from the thread it lives in
// (the studio moves it to its own I/O thread, serial_live_session.h, so a busy UI does not
// delay the receive times; tests use it in the main thread).
#include <QElapsedTimer>
#include <QObject>
#include <QSerialPort>
#include <QString>
#include <QTimer>
#include <deque>
#include <memory>
#include <optional>

#include "app/studio/serial_settings.h"
#include "core/io/native_log_writer.h"
#include "core/io/scan_record.h"
#include "core/sensor/lms_connection.h"

namespace parkmap::studio {

class SerialPortTransport;
class SerialUdpOdometry;

struct LiveStats {
  lms::LmsState state = lms::LmsState::kIdle;
  double frames_per_s = 0.0;  // scans over the last second
  int64_t scans = 0;
  int64_t crc_errors = 0;
  int64_t reconnects = 0;
  int64_t naks = 0;
  int64_t odometry = 0;  // odometry readings received
  bool recording = false;
  int64_t recorded_telegrams = 0;
};

class SerialLiveSource : public QObject, private lms::LmsListener {
  Q_OBJECT

 public:
  explicit SerialLiveSource(QObject* parent = nullptr);
  ~SerialLiveSource() override;

  // Starts connecting (asynchronous; progress through the signals). Restarts if running.
  void start(const SerialSettings& settings);
  // Stops continuous output, closes the port, ends any recording.
  void stop();
  bool running() const;
  const SerialSettings& settings() const { return settings_; }

  // Records every telegram (and odometry) from now on to `path` (native_log_writer.h).
  bool start_recording(const QString& path, QString* error);
  // Flushes and closes the recording (renamed from .part to its name); false + error on failure.
  bool stop_recording(QString* error = nullptr);
  bool recording() const { return recorder_ != nullptr; }

  LiveStats stats() const;
  const lms::LmsConnection* connection() const { return conn_.get(); }

 signals:
  void scan_received(parkmap::ScanRecord record);
  void state_changed(int state, QString message);  // state: lms::LmsState
  void error_occurred(int kind, QString message);  // kind: lms::LmsErrorKind
  void stats_changed(parkmap::studio::LiveStats stats);
  void log_message(QString line);

 private:
  void on_scan(const LaserScan& scan) override;
  void on_telegram(std::span<const uint8_t> raw, double t_s) override;
  void on_state(lms::LmsState state, const std::string& message) override;
  void on_error(lms::LmsErrorKind kind, const std::string& message) override;

  void read_port();
  void tick();
  double now_s() const;
  void write_session();
  void say(const QString& line);

  SerialSettings settings_;
  QSerialPort port_;
  std::unique_ptr<SerialPortTransport> transport_;
  std::unique_ptr<lms::LmsConnection> conn_;
  std::unique_ptr<SerialUdpOdometry> odometry_;
  std::unique_ptr<NativeLogWriter> recorder_;
  QTimer tick_timer_;
  QElapsedTimer clock_;
  double epoch0_s_ = 0.0;
  double last_stats_s_ = 0.0;
  double last_flush_s_ = 0.0;
  std::deque<double> recent_scans_s_;
  bool port_failed_ = false;
  QString port_error_;
};

}  // namespace parkmap::studio
