#pragma once
// Live odometry for the CLI: "ODOM t x y theta" datagrams on a loopback UDP port
// (core/sensor/odometry_datagram.h). Non-blocking; poll() drains what arrived.
#include <optional>
#include <vector>

#include "core/scan/odometry.h"

namespace parkmap::cli {

class UdpOdometryReceiver {
 public:
  // Binds 127.0.0.1:`port`. Throws IoError naming the port when it cannot.
  explicit UdpOdometryReceiver(int port);
  ~UdpOdometryReceiver();
  UdpOdometryReceiver(const UdpOdometryReceiver&) = delete;
  UdpOdometryReceiver& operator=(const UdpOdometryReceiver&) = delete;

  // Readings received since the last call, in arrival order.
  std::vector<Odometry> poll();
  int bad_lines() const { return bad_; }
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
  int bad_ = 0;
};

}  // namespace parkmap::cli
