#include "app/cli/serial_odometry_udp.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "core/io/diagnostic.h"
#include "core/sensor/odometry_datagram.h"

namespace parkmap::cli {

UdpOdometryReceiver::UdpOdometryReceiver(int port) {
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw IoError(std::string("cannot create a UDP socket: ") + std::strerror(errno));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    const int e = errno;
    ::close(fd_);
    fd_ = -1;
    throw IoError("cannot listen for odometry on UDP 127.0.0.1:" + std::to_string(port) + ": " +
                  std::strerror(e));
  }
}

UdpOdometryReceiver::~UdpOdometryReceiver() {
  if (fd_ >= 0) ::close(fd_);
}

std::vector<Odometry> UdpOdometryReceiver::poll() {
  std::vector<Odometry> out;
  char buf[2048];
  for (;;) {
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n <= 0) break;
    for (const auto& o :
         parse_odometry_datagram(std::string_view(buf, static_cast<size_t>(n)), bad_)) {
      out.push_back(o);
    }
  }
  return out;
}

}  // namespace parkmap::cli
