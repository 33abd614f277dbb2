#pragma once
// The simulated scanner's end of the serial line: a new pseudo-terminal (the host opens its
// /dev/pts/N, optionally through a stable symlink) or an existing tty (a real serial port or
// one end of a socat pair). I/O is non-blocking; bytes that do not fit are dropped, as a real
// scanner's transmitter does not wait for anyone. Not thread-safe.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace parkmap::lms_sim {

class SimPort {
 public:
  // A new pty; `link` (may be empty) becomes a symlink to its slave. Throws std::runtime_error.
  static SimPort open_pty(const std::string& link);
  // An existing tty. Throws std::runtime_error naming it.
  static SimPort open_tty(const std::string& path);
  SimPort(SimPort&& other) noexcept;
  SimPort& operator=(SimPort&& other) noexcept;
  ~SimPort();

  // The path the host opens: the pty's /dev/pts/N (or the tty's path).
  const std::string& host_path() const { return host_path_; }
  const std::string& link() const { return link_; }
  bool is_pty() const { return is_pty_; }
  int fd() const { return fd_; }

  // The host's line speed (pty only: read through the master), 0 when unknown.
  int host_baud() const;
  // The device's own line speed (real tty only; a pty has none of its own).
  void set_device_baud(int baud);

  // Reads what is there (possibly nothing). Returns false when the line is hung up.
  bool read_some(std::vector<uint8_t>& out);
  // Writes what fits; returns the number of bytes written.
  size_t write_some(std::span<const uint8_t> bytes);

  // pty only: the port disappears (the host's handle fails, the link is removed) until
  // replug() creates a new pty behind the same link.
  void unplug();
  void replug();
  bool plugged() const { return fd_ >= 0; }

 private:
  SimPort() = default;
  void close_fds();

  int fd_ = -1;        // master (pty) or the tty
  int slave_fd_ = -1;  // kept open so the host's closing does not hang the master up
  bool is_pty_ = false;
  std::string host_path_;
  std::string link_;
};

}  // namespace parkmap::lms_sim
