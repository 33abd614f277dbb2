#include "core/io/map_extent.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>

namespace parkmap {

MapExtent map_extent(const VehicleMap& map, const std::vector<Eigen::Vector2d>& scan_points,
                     double margin_m) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  double x0 = inf, y0 = inf, x1 = -inf, y1 = -inf;
  auto add = [&](const Eigen::Vector2d& p) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return;
    x0 = std::min(x0, p.x());
    y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x());
    y1 = std::max(y1, p.y());
  };
  add({0.0, 0.0});
  for (const auto& v : map.vehicles) {
    for (const auto& c : v.box().corners()) add(c);
  }
  for (const auto& t : map.trees) {
    const double r = 0.5 * std::max(0.0, t.diameter_m);
    add(t.position - Eigen::Vector2d(r, r));
    add(t.position + Eigen::Vector2d(r, r));
  }
  for (const auto& tp : map.trajectory) add(tp.pose.translation());
  for (const auto& p : scan_points) add(p);
  if (map.vehicles.empty() && map.trees.empty() && map.trajectory.empty() && scan_points.empty()) {
    x0 = y0 = -10.0;
    x1 = y1 = 10.0;
  }
  // A degenerate extent (e.g. one point) still needs an area to draw into.
  if (x1 - x0 < 1.0) x1 = x0 + 1.0;
  if (y1 - y0 < 1.0) y1 = y0 + 1.0;
  return {x0 - margin_m, y0 - margin_m, x1 + margin_m, y1 + margin_m};
}

double nice_length_m(double max_m) {
  const double decade = std::pow(10.0, std::floor(std::log10(max_m)));
  for (double f : {5.0, 2.0, 1.0}) {
    if (f * decade <= max_m * (1.0 + 1e-12)) return f * decade;
  }
  return decade;
}

std::string length_label(double m) {
  // Round to the micrometre first so 5 x 0.01 prints as "0.05", not "0.05000000000000001".
  const double rounded = std::round(m * 1e6) / 1e6;
  std::array<char, 32> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), rounded);
  return std::string(buf.data(), res.ptr);
}

}  // namespace parkmap
