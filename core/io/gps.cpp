#include "core/io/gps.h"

#include "core/io/line_reader.h"
#include "core/io/text_fields.h"
#include "core/io/victoria_park_reader.h"

namespace parkmap {

std::vector<GpsFix> read_victoria_gps(const std::string& path, ReadStats* stats) {
  ReadStats local;
  ReadStats& st = stats != nullptr ? *stats : local;
  LineReader lines(open_victoria_park_file(path, "GPS.txt"));
  std::vector<GpsFix> fixes;
  std::vector<std::string_view> f;
  while (auto line = lines.next()) {
    ++st.lines;
    split_fields(*line, f);
    if (f.empty()) continue;
    GpsFix fix;
    double lat = 0.0, lon = 0.0;
    if (f.size() != 3 || !parse_double(f[0], fix.t_s) || !parse_double(f[1], lat) ||
        !parse_double(f[2], lon)) {
      st.skip(Diagnostic{
          lines.name(), lines.line_number(), -1,
          "expected 't_s lat_m lon_m' (3 numbers), found " + std::to_string(f.size()) + " fields"});
      continue;
    }
    fix.x_m = lon;
    fix.y_m = lat;
    fixes.push_back(fix);
    ++st.records;
  }
  return fixes;
}

}  // namespace parkmap
