#pragma once
// LmsTransport over QSerialPort (8N1, no flow control) for the studio's live source. The port
// is read by its owner through readyRead; errors are mapped to the connection's error kinds
// with messages that say what to do. GUI (or the owning) thread only.
#include <QSerialPort>
#include <QString>

#include "core/sensor/lms_transport.h"

namespace parkmap::studio {

// Maps a QSerialPort error on `port` to an error kind and a message with a hint (no such port,
// permission denied -> dialout group, busy, removed).
lms::TransportError serial_port_error(QSerialPort::SerialPortError error, const QString& port,
                                      const QString& detail);

class SerialPortTransport final : public lms::LmsTransport {
 public:
  explicit SerialPortTransport(QSerialPort& port, QString path);

  bool open(int baud, lms::TransportError& error) override;
  void close() override;
  bool set_baud(int baud, lms::TransportError& error) override;
  bool write(std::span<const uint8_t> bytes, lms::TransportError& error) override;
  void discard_input() override;
  std::string name() const override { return path_.toStdString(); }

 private:
  QSerialPort& port_;
  QString path_;
};

}  // namespace parkmap::studio
