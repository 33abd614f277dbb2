#include "core/io/trajectory_csv.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <ostream>
#include <string_view>

#include "core/io/atomic_file.h"
#include "core/io/text_fields.h"

namespace parkmap {
namespace {

bool parse(std::string_view field, double& v) {
  while (!field.empty() && (field.front() == ' ')) field.remove_prefix(1);
  while (!field.empty() && (field.back() == ' ' || field.back() == '\r')) field.remove_suffix(1);
  if (field.empty()) return false;
  const auto r = std::from_chars(field.data(), field.data() + field.size(), v);
  return r.ec == std::errc() && r.ptr == field.data() + field.size();
}

}  // namespace

void write_trajectory_csv(std::ostream& out, const Trajectory& trajectory) {
  out << kTrajectoryCsvHeader << '\n';
  for (const TimedPose& p : trajectory) {
    write_shortest(out, p.t_s);
    out << ',';
    write_shortest(out, p.pose.x);
    out << ',';
    write_shortest(out, p.pose.y);
    out << ',';
    write_shortest(out, p.pose.theta);
    out << '\n';
  }
}

void save_trajectory_csv(const std::string& path, const Trajectory& trajectory) {
  write_file_atomically(path, [&](std::ostream& out) { write_trajectory_csv(out, trajectory); });
}

Trajectory load_trajectory_csv(const std::string& path, ReadStats* stats) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open " + path + ": " + std::strerror(errno));
  ReadStats local;
  ReadStats& st = stats ? *stats : local;
  std::string line;
  if (!std::getline(in, line) || line.rfind(kTrajectoryCsvHeader, 0) != 0) {
    throw InputError(
        Diagnostic{path, 1, -1, std::string("expected the header ") + kTrajectoryCsvHeader});
  }
  st.lines = 1;
  Trajectory t;
  while (std::getline(in, line)) {
    ++st.lines;
    if (line.empty() || line == "\r") continue;
    double v[4];
    std::string_view rest(line);
    bool ok = true;
    for (int k = 0; k < 4 && ok; ++k) {
      const size_t comma = k < 3 ? rest.find(',') : std::string_view::npos;
      if (k < 3 && comma == std::string_view::npos) {
        ok = false;
        break;
      }
      ok = parse(rest.substr(0, comma), v[k]);
      if (k < 3) rest.remove_prefix(comma + 1);
    }
    if (!ok || (!t.empty() && v[0] < t.back().t_s)) {
      st.skip(
          Diagnostic{path, st.lines, -1, "expected 4 numbers t_s,x_m,y_m,theta_rad in time order"});
      continue;
    }
    ++st.records;
    t.push_back({v[0], Pose2(v[1], v[2], v[3])});
  }
  if (in.bad()) throw IoError("cannot read " + path);
  return t;
}

}  // namespace parkmap
