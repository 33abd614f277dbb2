#include "app/cli/serial_args.h"

#include "core/sensor/lms_commands.h"

namespace parkmap::cli {

const std::set<std::string>& serial_value_options() {
  static const std::set<std::string> names = {"baud", "variant", "units", "odom-udp",
                                              "connect-tries"};
  return names;
}

SerialSourceOptions serial_options_from_args(const Args& args, const std::string& port) {
  SerialSourceOptions o;
  o.port = port;
  o.lms.baud = static_cast<int>(args.integer("baud", 38400));
  if (!lms::baud_mode(o.lms.baud)) {
    throw UsageError("--baud " + std::to_string(o.lms.baud) +
                     ": an LMS 2xx runs at 9600, 19200, 38400 or 500000");
  }
  const std::string v = args.value("variant").value_or("180x0.5");
  const auto variant = lms::LmsVariant::parse(v);
  if (!variant)
    throw UsageError("--variant " + v + ": expected 180x1, 180x0.5, 100x1, 100x0.5 or 100x0.25");
  o.lms.angle_deg = variant->angle_deg;
  o.lms.resolution_cdeg = variant->resolution_cdeg;
  const std::string units = args.value("units").value_or("cm");
  if (units != "cm" && units != "mm") throw UsageError("--units is cm or mm");
  o.lms.units_mm = units == "mm";
  o.odometry_udp_port = static_cast<int>(args.integer("odom-udp", 0));
  if (o.odometry_udp_port < 0 || o.odometry_udp_port > 65535)
    throw UsageError("--odom-udp: a UDP port 1..65535");
  // The first connection fails fast (a wrong port is an error, not a wait); after that the
  // source reconnects for ever.
  o.lms.connect_attempts = static_cast<int>(args.integer("connect-tries", 1));
  if (o.lms.connect_attempts < 0) throw UsageError("--connect-tries must be >= 0 (0 = for ever)");
  return o;
}

}  // namespace parkmap::cli
