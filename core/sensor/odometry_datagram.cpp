#include "core/sensor/odometry_datagram.h"

#include "core/io/text_fields.h"

namespace parkmap {

std::optional<Odometry> parse_odometry_line(std::string_view line, std::string& error) {
  std::vector<std::string_view> f;
  split_fields(line, f);
  double v[4];
  if (f.size() != 5 || f[0] != "ODOM") {
    error = "expected 'ODOM t_s x_m y_m theta_rad'";
    return std::nullopt;
  }
  for (int i = 0; i < 4; ++i) {
    if (!parse_double(f[static_cast<size_t>(i) + 1], v[i])) {
      error = "ODOM: field " + std::to_string(i + 2) + " is not a number";
      return std::nullopt;
    }
  }
  return Odometry{v[0], Pose2(v[1], v[2], v[3])};
}

std::vector<Odometry> parse_odometry_datagram(std::string_view datagram, int& bad) {
  std::vector<Odometry> out;
  size_t start = 0;
  while (start < datagram.size()) {
    size_t end = datagram.find('\n', start);
    if (end == std::string_view::npos) end = datagram.size();
    const std::string_view line = datagram.substr(start, end - start);
    start = end + 1;
    std::vector<std::string_view> f;
    split_fields(line, f);
    if (f.empty()) continue;
    std::string error;
    if (auto o = parse_odometry_line(line, error)) {
      out.push_back(*o);
    } else {
      ++bad;
    }
  }
  return out;
}

}  // namespace parkmap
