#pragma once
// Live odometry as text datagrams (a loopback UDP socket, or any line stream):
//   ODOM t_s x_m y_m theta_rad
// one reading per line, the robot's dead-reckoned pose in its odometry frame. Used by the
// studio and the CLI while streaming from a scanner.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/scan/odometry.h"

namespace parkmap {

// Parses one line; nullopt (with `error` saying what was expected) when it is not a reading.
std::optional<Odometry> parse_odometry_line(std::string_view line, std::string& error);

// Every reading in a datagram of one or more lines; malformed lines are counted in `bad`.
std::vector<Odometry> parse_odometry_datagram(std::string_view datagram, int& bad);

}  // namespace parkmap
