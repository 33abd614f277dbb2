#include "app/studio/serial_live_source.h"

#include <QDateTime>
#include <QtGlobal>

#include "app/studio/serial_port_transport.h"
#include "app/studio/serial_udp_odometry.h"

namespace parkmap::studio {

SerialLiveSource::SerialLiveSource(QObject* parent)
    : QObject(parent), port_(this), tick_timer_(this) {
  // port_ and tick_timer_ are children so that moveToThread() takes them along.
  connect(&port_, &QSerialPort::readyRead, this, &SerialLiveSource::read_port);
  // Port failures (e.g. the adapter unplugged) are noted here and handed to the connection
  // from the tick, never re-entrantly from inside one of its own calls.
  connect(&port_, &QSerialPort::errorOccurred, this, [this](QSerialPort::SerialPortError e) {
    if (e == QSerialPort::ResourceError && port_.isOpen()) {
      port_failed_ = true;
      port_error_ = port_.errorString();
    }
  });
  connect(&tick_timer_, &QTimer::timeout, this, &SerialLiveSource::tick);
  tick_timer_.setInterval(static_cast<int>(lms::LmsConnection::tick_s() * 1000));
}

SerialLiveSource::~SerialLiveSource() { stop(); }

double SerialLiveSource::now_s() const {
  return epoch0_s_ + static_cast<double>(clock_.nsecsElapsed()) * 1e-9;
}

void SerialLiveSource::say(const QString& line) {
  qInfo("live: %s", qPrintable(line));
  emit log_message(line);
}

void SerialLiveSource::start(const SerialSettings& settings) {
  stop();
  settings_ = settings;
  clock_.start();
  epoch0_s_ = static_cast<double>(QDateTime::currentMSecsSinceEpoch()) * 1e-3;
  recent_scans_s_.clear();
  port_failed_ = false;
  odometry_.reset();
  if (settings.odometry_udp_port > 0) {
    odometry_ = std::make_unique<SerialUdpOdometry>();
    QString error;
    if (!odometry_->listen(settings.odometry_udp_port, &error)) {
      say(error + "; running laser-only");
      odometry_.reset();
    } else {
      connect(odometry_.get(), &SerialUdpOdometry::received, this, [this](const Odometry& o) {
        if (recorder_) recorder_->odometry(now_s(), o.pose);
      });
      say(QString("odometry from UDP 127.0.0.1:%1").arg(settings.odometry_udp_port));
    }
  } else {
    say("no odometry source: laser-only");
  }
  transport_ = std::make_unique<SerialPortTransport>(port_, settings.port);
  lms::LmsListener& listener = *this;
  conn_ = std::make_unique<lms::LmsConnection>(*transport_, listener, settings.lms_options());
  tick_timer_.start();
  conn_->start(now_s());
}

void SerialLiveSource::stop() {
  tick_timer_.stop();
  if (conn_ && conn_->state() != lms::LmsState::kStopped) conn_->stop(now_s());
  stop_recording();
}

bool SerialLiveSource::running() const {
  return conn_ && conn_->state() != lms::LmsState::kStopped &&
         conn_->state() != lms::LmsState::kFailed;
}

void SerialLiveSource::read_port() {
  const QByteArray data = port_.readAll();
  if (data.isEmpty() || !conn_) return;
  conn_->on_bytes(std::span(reinterpret_cast<const uint8_t*>(data.constData()),
                            static_cast<size_t>(data.size())),
                  now_s());
}

void SerialLiveSource::tick() {
  if (!conn_) return;
  if (port_failed_) {
    port_failed_ = false;
    conn_->on_transport_error(
        serial_port_error(QSerialPort::ResourceError, settings_.port, port_error_), now_s());
  }
  conn_->on_tick(now_s());
  const double t = now_s();
  while (!recent_scans_s_.empty() && recent_scans_s_.front() < t - 1.0) recent_scans_s_.pop_front();
  if (t - last_stats_s_ >= 0.25) {
    last_stats_s_ = t;
    emit stats_changed(stats());
  }
  if (recorder_ && t - last_flush_s_ >= 1.0) {
    last_flush_s_ = t;
    try {
      recorder_->flush();
    } catch (const std::exception& e) {
      say(QString("recording failed: %1").arg(e.what()));
      recorder_.reset();
    }
  }
}

LiveStats SerialLiveSource::stats() const {
  LiveStats s;
  if (!conn_) return s;
  const auto& c = conn_->stats();
  s.state = conn_->state();
  s.frames_per_s = static_cast<double>(recent_scans_s_.size());
  s.scans = c.scans;
  s.crc_errors = c.crc_errors;
  s.reconnects = c.reconnects;
  s.naks = c.naks;
  s.odometry = odometry_ ? odometry_->readings() : 0;
  s.recording = recorder_ != nullptr;
  s.recorded_telegrams = recorder_ ? recorder_->telegrams() : 0;
  return s;
}

void SerialLiveSource::on_scan(const LaserScan& scan) {
  recent_scans_s_.push_back(now_s());
  ScanRecord rec;
  rec.scan = scan;
  if (odometry_) rec.odometry = odometry_->latest();
  emit scan_received(rec);
}

void SerialLiveSource::on_telegram(std::span<const uint8_t> raw, double t_s) {
  if (recorder_) recorder_->telegram(t_s, raw);
}

void SerialLiveSource::write_session() {
  if (!recorder_ || !conn_) return;
  recorder_->session(now_s(),
                     NativeSession{conn_->variant(), conn_->units(), conn_->measuring_mode(),
                                   conn_->baud(), settings_.port.toStdString()});
}

void SerialLiveSource::on_state(lms::LmsState state, const std::string& message) {
  if (state == lms::LmsState::kStreaming) write_session();
  say(QString::fromStdString(message));
  emit state_changed(static_cast<int>(state), QString::fromStdString(message));
}

void SerialLiveSource::on_error(lms::LmsErrorKind kind, const std::string& message) {
  say(QString("%1: %2").arg(lms::error_kind_name(kind)).arg(QString::fromStdString(message)));
  emit error_occurred(static_cast<int>(kind), QString::fromStdString(message));
}

bool SerialLiveSource::start_recording(const QString& path, QString* error) {
  try {
    stop_recording();
    recorder_ = std::make_unique<NativeLogWriter>(path.toStdString());
    recorder_->comment("parkmap-studio " PARKMAP_VERSION " live recording of " +
                       settings_.port.toStdString());
    if (conn_ && conn_->state() == lms::LmsState::kStreaming) write_session();
    say("recording to " + path);
    return true;
  } catch (const std::exception& e) {
    recorder_.reset();
    if (error) *error = e.what();
    return false;
  }
}

bool SerialLiveSource::stop_recording(QString* error) {
  if (!recorder_) return true;
  auto rec = std::move(recorder_);
  try {
    rec->close();
    say(QString("recording saved: %1 (%2 telegrams)")
            .arg(QString::fromStdString(rec->path()))
            .arg(rec->telegrams()));
    return true;
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    say(QString("recording failed: %1").arg(e.what()));
    return false;
  }
}

}  // namespace parkmap::studio
