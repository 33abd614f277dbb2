#include "core/io/csv_export.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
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

double sigma(double variance) { return std::sqrt(std::max(0.0, variance)); }

}  // namespace

void write_vehicles_csv(std::ostream& out, const VehicleMap& map) {
  out << kVehiclesCsvHeader << "\n";
  for (const auto& v : map.vehicles) {
    out << v.id << ',' << number(v.pose.x) << ',' << number(v.pose.y) << ',' << number(v.pose.theta)
        << ',' << number(v.length_m) << ',' << number(v.width_m) << ',' << number(v.support) << ','
        << v.observations << ',' << number(v.first_seen_s) << ',' << number(v.last_seen_s) << ','
        << number(v.cov(0, 0)) << ',' << number(v.cov(0, 1)) << ',' << number(v.cov(0, 2)) << ','
        << number(v.cov(1, 1)) << ',' << number(v.cov(1, 2)) << ',' << number(v.cov(2, 2)) << ','
        << number(v.length_std_m) << ',' << number(v.width_std_m) << ',' << to_string(v.size_class)
        << "\n";
  }
}

void export_vehicles_csv(const std::string& path, const VehicleMap& map) {
  write_file_atomically(path, [&](std::ostream& out) { write_vehicles_csv(out, map); });
}

void write_trees_csv(std::ostream& out, const VehicleMap& map) {
  out << kTreesCsvHeader << "\n";
  for (const auto& t : map.trees) {
    out << t.id << ',' << number(t.position.x()) << ',' << number(t.position.y()) << ','
        << number(t.diameter_m) << ',' << number(sigma(t.cov(0, 0))) << ','
        << number(sigma(t.cov(1, 1))) << ',' << t.observations << ',' << number(t.first_seen_s)
        << ',' << number(t.last_seen_s) << "\n";
  }
}

void export_trees_csv(const std::string& path, const VehicleMap& map) {
  write_file_atomically(path, [&](std::ostream& out) { write_trees_csv(out, map); });
}

std::vector<std::string> export_map_csv(const std::string& vehicles_path, const VehicleMap& map) {
  std::vector<std::string> written;
  export_vehicles_csv(vehicles_path, map);
  written.push_back(vehicles_path);
  if (!map.trees.empty()) {
    const std::string trees_path =
        (std::filesystem::path(vehicles_path).parent_path() / kTreesCsvName).string();
    export_trees_csv(trees_path, map);
    written.push_back(trees_path);
  }
  return written;
}

}  // namespace parkmap
