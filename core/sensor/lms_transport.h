#pragma once
// The byte pipe under an LMS connection: a serial port (QSerialPort in the studio, termios in
// the CLI) or an in-memory pipe in tests. Received bytes are pushed into the connection by
// the owner (LmsConnection::on_bytes); this interface covers what the connection drives.
#include <cstdint>
#include <span>
#include <string>

namespace parkmap::lms {

enum class LmsErrorKind {
  kNoSuchPort,        // the port does not exist (unplugged USB adapter, typo)
  kPermissionDenied,  // no access (not in the dialout group)
  kPortIo,            // other open/read/write failure of the port
  kNoResponse,        // nothing answered at any baud rate
  kWrongDevice,       // bytes arrive but they are not an LMS 2xx speaking
  kBaudMismatch,      // the scanner accepted a baud switch but is not heard at the new rate
  kRefused,           // the scanner refused a setting (password, variant, configuration)
  kTimeout,           // a request got no reply after every retry
  kSilence,           // the stream stopped (unplugged, powered off)
};

const char* error_kind_name(LmsErrorKind kind);

struct TransportError {
  LmsErrorKind kind = LmsErrorKind::kPortIo;
  std::string message;  // names the port and what went wrong, with a hint when there is one
};

class LmsTransport {
 public:
  virtual ~LmsTransport() = default;
  // Opens (or reopens) the port at `baud`, 8 data bits, no parity, 1 stop bit, raw.
  virtual bool open(int baud, TransportError& error) = 0;
  virtual void close() = 0;
  // Changes the host side's rate on the open port.
  virtual bool set_baud(int baud, TransportError& error) = 0;
  virtual bool write(std::span<const uint8_t> bytes, TransportError& error) = 0;
  // Drops bytes received but not yet read (stale input before a probe).
  virtual void discard_input() {}
  // The port's name for messages, e.g. "/dev/ttyUSB0".
  virtual std::string name() const = 0;
};

}  // namespace parkmap::lms
