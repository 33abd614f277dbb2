#pragma once
// A serial port through POSIX termios, the CLI's LmsTransport (no Qt): 8N1, raw, no flow
// control, non-blocking. Rates 9600, 19200, 38400 and 500000 baud. Not thread-safe.
#include <cstdint>
#include <string>
#include <vector>

#include "core/sensor/lms_transport.h"

namespace parkmap::cli {

class PosixSerialPort final : public lms::LmsTransport {
 public:
  explicit PosixSerialPort(std::string path);
  ~PosixSerialPort() override;
  PosixSerialPort(const PosixSerialPort&) = delete;
  PosixSerialPort& operator=(const PosixSerialPort&) = delete;

  // Errors name the port and say what to do: no such port, permission denied (with the
  // dialout-group hint), busy, not a serial port.
  bool open(int baud, lms::TransportError& error) override;
  void close() override;
  bool set_baud(int baud, lms::TransportError& error) override;
  bool write(std::span<const uint8_t> bytes, lms::TransportError& error) override;
  void discard_input() override;
  std::string name() const override { return path_; }

  // Waits up to `timeout_ms` for input and appends what arrived. False with `error` set when
  // the port failed (e.g. the USB adapter was unplugged).
  bool read_some(std::vector<uint8_t>& out, int timeout_ms, lms::TransportError& error);
  bool is_open() const { return fd_ >= 0; }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace parkmap::cli
