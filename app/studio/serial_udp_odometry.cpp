#include "app/studio/serial_udp_odometry.h"

#include <QNetworkDatagram>

#include "core/sensor/odometry_datagram.h"

namespace parkmap::studio {

SerialUdpOdometry::SerialUdpOdometry(QObject* parent) : QObject(parent) {
  connect(&socket_, &QUdpSocket::readyRead, this, &SerialUdpOdometry::read_pending);
}

bool SerialUdpOdometry::listen(int port, QString* error) {
  if (socket_.bind(QHostAddress::LocalHost, static_cast<quint16>(port))) return true;
  if (error) {
    *error = QString("cannot listen for odometry on UDP 127.0.0.1:%1: %2")
                 .arg(port)
                 .arg(socket_.errorString());
  }
  return false;
}

void SerialUdpOdometry::read_pending() {
  while (socket_.hasPendingDatagrams()) {
    const QByteArray data = socket_.receiveDatagram().data();
    for (const auto& o :
         parse_odometry_datagram(std::string_view(data.constData(), data.size()), bad_)) {
      latest_ = o;
      ++readings_;
      emit received(o);
    }
  }
}

}  // namespace parkmap::studio
