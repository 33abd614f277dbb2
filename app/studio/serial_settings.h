#pragma once
// What the user picks to go live with a scanner (the Connect dialog's result).
#include <QString>

#include "core/sensor/lms_options.h"
#include "core/sensor/lms_variant.h"

namespace parkmap::studio {

struct SerialSettings {
  QString port;      // system location, e.g. /dev/ttyUSB0 or /dev/pts/3
  int baud = 38400;  // session rate after the handshake
  lms::LmsVariant variant{180, 50};
  bool units_mm = false;
  int odometry_udp_port = 0;  // > 0: "ODOM t x y theta" datagrams on 127.0.0.1:port
  lms::LmsOptions advanced;   // timeouts, retries, backoff; baud, variant, units come from above

  lms::LmsOptions lms_options() const {
    lms::LmsOptions o = advanced;
    o.baud = baud;
    o.angle_deg = variant.angle_deg;
    o.resolution_cdeg = variant.resolution_cdeg;
    o.units_mm = units_mm;
    return o;
  }
};

}  // namespace parkmap::studio
