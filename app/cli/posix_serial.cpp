#include "app/cli/posix_serial.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace parkmap::cli {

namespace {

speed_t speed_constant(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 500000:
      return B500000;
    default:
      return B0;
  }
}

lms::TransportError open_error(const std::string& path, int err) {
  switch (err) {
    case ENOENT:
    case ENODEV:
    case ENXIO:
      return {lms::LmsErrorKind::kNoSuchPort,
              "no such port " + path + " (is the scanner's serial adapter plugged in?)"};
    case EACCES:
    case EPERM:
      return {lms::LmsErrorKind::kPermissionDenied,
              "permission denied opening " + path +
                  ": add your user to the dialout group (sudo usermod -aG dialout $USER) and log "
                  "in again"};
    case EBUSY:
      return {lms::LmsErrorKind::kPortIo, path + " is busy: another program has it open"};
    default:
      return {lms::LmsErrorKind::kPortIo, "cannot open " + path + ": " + std::strerror(err)};
  }
}

}  // namespace

PosixSerialPort::PosixSerialPort(std::string path) : path_(std::move(path)) {}

PosixSerialPort::~PosixSerialPort() { close(); }

bool PosixSerialPort::open(int baud, lms::TransportError& error) {
  close();
  fd_ = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    error = open_error(path_, errno);
    return false;
  }
  if (!isatty(fd_)) {
    close();
    error = {lms::LmsErrorKind::kWrongDevice, path_ + " is not a serial port"};
    return false;
  }
  return set_baud(baud, error);
}

void PosixSerialPort::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool PosixSerialPort::set_baud(int baud, lms::TransportError& error) {
  const speed_t speed = speed_constant(baud);
  termios t{};
  if (speed == B0 || tcgetattr(fd_, &t) != 0) {
    error = {lms::LmsErrorKind::kPortIo,
             "cannot set " + path_ + " to " + std::to_string(baud) + " baud" +
                 (speed == B0 ? "" : std::string(": ") + std::strerror(errno))};
    return false;
  }
  cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  t.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  cfsetispeed(&t, speed);
  cfsetospeed(&t, speed);
  if (tcsetattr(fd_, TCSADRAIN, &t) != 0) {
    error = {lms::LmsErrorKind::kPortIo, "cannot set " + path_ + " to " + std::to_string(baud) +
                                             " baud: " + std::strerror(errno)};
    return false;
  }
  return true;
}

bool PosixSerialPort::write(std::span<const uint8_t> bytes, lms::TransportError& error) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, 1000) > 0) continue;
    }
    error = {lms::LmsErrorKind::kPortIo,
             "cannot write to " + path_ + ": " + (n < 0 ? std::strerror(errno) : "timed out")};
    return false;
  }
  return true;
}

void PosixSerialPort::discard_input() {
  if (fd_ >= 0) tcflush(fd_, TCIFLUSH);
}

bool PosixSerialPort::read_some(std::vector<uint8_t>& out, int timeout_ms,
                                lms::TransportError& error) {
  if (fd_ < 0) return true;
  pollfd p{fd_, POLLIN, 0};
  const int ready = ::poll(&p, 1, timeout_ms);
  if (ready <= 0) return true;
  uint8_t buf[4096];
  for (;;) {
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n > 0) {
      out.insert(out.end(), buf, buf + n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) return true;
    if (n == 0 && !(p.revents & (POLLHUP | POLLERR))) return true;
    error = {
        lms::LmsErrorKind::kPortIo,
        path_ + " failed: " + (n < 0 ? std::strerror(errno) : "hung up") + " (adapter unplugged?)"};
    return false;
  }
}

}  // namespace parkmap::cli
