#include "app/studio/serial_port_transport.h"

namespace parkmap::studio {

lms::TransportError serial_port_error(QSerialPort::SerialPortError error, const QString& port,
                                      const QString& detail) {
  const std::string p = port.toStdString();
  const std::string d = detail.toStdString();
  switch (error) {
    case QSerialPort::DeviceNotFoundError:
      return {lms::LmsErrorKind::kNoSuchPort,
              "no such port " + p + " (is the scanner's serial adapter plugged in?)"};
    case QSerialPort::PermissionError:
      return {lms::LmsErrorKind::kPermissionDenied,
              "permission denied opening " + p +
                  ": add your user to the dialout group (sudo usermod -aG dialout $USER) and log "
                  "in again"};
    case QSerialPort::OpenError:
      return {lms::LmsErrorKind::kPortIo, p + " is already open"};
    case QSerialPort::ResourceError:
      return {lms::LmsErrorKind::kPortIo, p + " failed: " + d + " (adapter unplugged?)"};
    default:
      return {lms::LmsErrorKind::kPortIo, p + ": " + d};
  }
}

SerialPortTransport::SerialPortTransport(QSerialPort& port, QString path)
    : port_(port), path_(std::move(path)) {}

bool SerialPortTransport::open(int baud, lms::TransportError& error) {
  close();
  port_.setPortName(path_);
  port_.setBaudRate(baud);
  port_.setDataBits(QSerialPort::Data8);
  port_.setParity(QSerialPort::NoParity);
  port_.setStopBits(QSerialPort::OneStop);
  port_.setFlowControl(QSerialPort::NoFlowControl);
  if (!port_.open(QIODevice::ReadWrite)) {
    error = serial_port_error(port_.error(), path_, port_.errorString());
    port_.clearError();
    return false;
  }
  return true;
}

void SerialPortTransport::close() {
  if (port_.isOpen()) port_.close();
  port_.clearError();
}

bool SerialPortTransport::set_baud(int baud, lms::TransportError& error) {
  if (!port_.setBaudRate(baud)) {
    error = {lms::LmsErrorKind::kBaudMismatch, "cannot set " + path_.toStdString() + " to " +
                                                   std::to_string(baud) +
                                                   " baud: " + port_.errorString().toStdString()};
    port_.clearError();
    return false;
  }
  return true;
}

bool SerialPortTransport::write(std::span<const uint8_t> bytes, lms::TransportError& error) {
  const auto n =
      port_.write(reinterpret_cast<const char*>(bytes.data()), static_cast<qint64>(bytes.size()));
  if (n != static_cast<qint64>(bytes.size())) {
    error = serial_port_error(port_.error(), path_, port_.errorString());
    port_.clearError();
    return false;
  }
  return true;
}

void SerialPortTransport::discard_input() {
  if (port_.isOpen()) port_.clear(QSerialPort::Input);
}

}  // namespace parkmap::studio
