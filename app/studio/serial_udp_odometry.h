#pragma once
// Live odometry for the studio: "ODOM t x y theta" datagrams on a loopback UDP port
// (core/sensor/odometry_datagram.h). GUI (owning) thread only.
#include <QObject>
#include <QUdpSocket>
#include <optional>

#include "core/scan/odometry.h"

namespace parkmap::studio {

class SerialUdpOdometry : public QObject {
  Q_OBJECT

 public:
  explicit SerialUdpOdometry(QObject* parent = nullptr);
  // Binds 127.0.0.1:port; false with `error` naming the port when it cannot.
  bool listen(int port, QString* error);
  std::optional<Odometry> latest() const { return latest_; }
  int readings() const { return readings_; }
  int bad_lines() const { return bad_; }

 signals:
  void received(parkmap::Odometry odometry);

 private:
  void read_pending();

  QUdpSocket socket_;
  std::optional<Odometry> latest_;
  int readings_ = 0;
  int bad_ = 0;
};

}  // namespace parkmap::studio
