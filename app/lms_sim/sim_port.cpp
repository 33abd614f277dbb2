#include "app/lms_sim/sim_port.h"

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "app/lms_sim/pty_speed.h"

namespace parkmap::lms_sim {

namespace {

void make_raw(int fd) {
  termios t{};
  if (tcgetattr(fd, &t) != 0) return;
  cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  tcsetattr(fd, TCSANOW, &t);
}

void set_nonblocking(int fd) { fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK); }

}  // namespace

SimPort SimPort::open_pty(const std::string& link) {
  SimPort p;
  p.is_pty_ = true;
  p.link_ = link;
  p.replug();
  return p;
}

SimPort SimPort::open_tty(const std::string& path) {
  SimPort p;
  p.fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (p.fd_ < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  make_raw(p.fd_);
  p.host_path_ = path;
  p.set_device_baud(9600);
  return p;
}

SimPort::SimPort(SimPort&& o) noexcept { *this = std::move(o); }

SimPort& SimPort::operator=(SimPort&& o) noexcept {
  if (this != &o) {
    close_fds();
    fd_ = o.fd_;
    slave_fd_ = o.slave_fd_;
    is_pty_ = o.is_pty_;
    host_path_ = std::move(o.host_path_);
    link_ = std::move(o.link_);
    o.fd_ = o.slave_fd_ = -1;
  }
  return *this;
}

SimPort::~SimPort() {
  close_fds();
  if (is_pty_ && !link_.empty()) {
    std::error_code ec;
    std::filesystem::remove(link_, ec);
  }
}

void SimPort::close_fds() {
  if (fd_ >= 0) ::close(fd_);
  if (slave_fd_ >= 0) ::close(slave_fd_);
  fd_ = slave_fd_ = -1;
}

int SimPort::host_baud() const { return is_pty_ && fd_ >= 0 ? tty_speed_baud(fd_) : 0; }

void SimPort::set_device_baud(int baud) {
  if (!is_pty_ && fd_ >= 0) set_tty_speed_baud(fd_, baud);
}

bool SimPort::read_some(std::vector<uint8_t>& out) {
  if (fd_ < 0) return false;
  uint8_t buf[4096];
  for (;;) {
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n > 0) {
      out.insert(out.end(), buf, buf + n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) return true;
    return n < 0 ? errno != EIO : true;  // EIO: the other side is gone
  }
}

size_t SimPort::write_some(std::span<const uint8_t> bytes) {
  if (fd_ < 0 || bytes.empty()) return 0;
  const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
  return n > 0 ? static_cast<size_t>(n) : 0;
}

void SimPort::unplug() {
  if (!is_pty_) return;
  close_fds();
  if (!link_.empty()) {
    std::error_code ec;
    std::filesystem::remove(link_, ec);
  }
}

void SimPort::replug() {
  close_fds();
  int master = -1, slave = -1;
  char name[256] = {};
  if (openpty(&master, &slave, name, nullptr, nullptr) != 0) {
    throw std::runtime_error(std::string("openpty failed: ") + std::strerror(errno));
  }
  make_raw(slave);
  set_nonblocking(master);
  fd_ = master;
  slave_fd_ = slave;
  host_path_ = name;
  if (!link_.empty()) {
    std::error_code ec;
    std::filesystem::remove(link_, ec);
    std::filesystem::create_symlink(host_path_, link_, ec);
    if (ec) throw std::runtime_error("cannot create link " + link_ + ": " + ec.message());
  }
}

}  // namespace parkmap::lms_sim
