#include "core/io/csv_export.h"

#include <array>
#include <charconv>
#include <ostream>

#include "core/io/atomic_file.h"

namespace parkmap {

namespace {

// Shortest representation that parses back to the same double (C++17 to_chars), independent
// of the stream's locale.
std::string number(double v) {
  std::array<char, 32> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), res.ptr);
}

}  // namespace

void write_vehicles_csv(std::ostream& out, const VehicleMap& map) {
  out << kVehiclesCsvHeader << "\n";
  for (const auto& v : map.vehicles) {
    out << v.id << ',' << number(v.pose.x) << ',' << number(v.pose.y) << ',' << number(v.pose.theta)
        << ',' << number(v.length_m) << ',' << number(v.width_m) << ',' << number(v.support) << ','
        << v.observations << ',' << number(v.first_seen_s) << ',' << number(v.last_seen_s) << ','
        << number(v.cov(0, 0)) << ',' << number(v.cov(0, 1)) << ',' << number(v.cov(0, 2)) << ','
        << number(v.cov(1, 1)) << ',' << number(v.cov(1, 2)) << ',' << number(v.cov(2, 2)) << "\n";
  }
}

void export_vehicles_csv(const std::string& path, const VehicleMap& map) {
  write_file_atomically(path, [&](std::ostream& out) { write_vehicles_csv(out, map); });
}

}  // namespace parkmap
