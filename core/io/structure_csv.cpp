#include "core/io/structure_csv.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string_view>

#include "core/io/atomic_file.h"
#include "core/io/text_fields.h"

namespace parkmap {
namespace {

bool parse(std::string_view field, double& v) {
  while (!field.empty() && field.front() == ' ') field.remove_prefix(1);
  while (!field.empty() && (field.back() == ' ' || field.back() == '\r')) field.remove_suffix(1);
  if (field.empty()) return false;
  const auto r = std::from_chars(field.data(), field.data() + field.size(), v);
  return r.ec == std::errc() && r.ptr == field.data() + field.size() && std::isfinite(v);
}

}  // namespace

void save_structure_csv(const std::string& path, const std::vector<Eigen::Vector2d>& points) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << kStructureCsvHeader << '\n';
    for (const Eigen::Vector2d& p : points)
      out << fixed_decimals(p.x(), 3) << ',' << fixed_decimals(p.y(), 3) << '\n';
  });
}

std::vector<Eigen::Vector2d> load_structure_csv(const std::string& path, ReadStats* stats) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open " + path + ": " + std::strerror(errno));
  ReadStats local;
  ReadStats& st = stats ? *stats : local;
  std::string line;
  if (!std::getline(in, line) || line.rfind(kStructureCsvHeader, 0) != 0)
    throw InputError(
        Diagnostic{path, 1, -1, std::string("expected the header ") + kStructureCsvHeader});
  st.lines = 1;
  std::vector<Eigen::Vector2d> points;
  while (std::getline(in, line)) {
    ++st.lines;
    if (line.empty() || line == "\r") continue;
    const std::string_view l(line);
    const size_t comma = l.find(',');
    double x = 0.0, y = 0.0;
    if (comma == std::string_view::npos || !parse(l.substr(0, comma), x) ||
        !parse(l.substr(comma + 1), y)) {
      st.skip(Diagnostic{path, st.lines, -1, "expected 2 numbers x_m,y_m"});
      continue;
    }
    ++st.records;
    points.emplace_back(x, y);
  }
  if (in.bad()) throw IoError("cannot read " + path);
  return points;
}

}  // namespace parkmap
