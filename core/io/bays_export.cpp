#include "core/io/bays_export.h"

#include <sstream>

#include "core/io/atomic_file.h"
#include "core/io/text_fields.h"

namespace parkmap {

using ojson = nlohmann::ordered_json;

const char* bay_state_name(BayState s) {
  switch (s) {
    case BayState::kOccupied:
      return "occupied";
    case BayState::kFree:
      return "free";
    case BayState::kUnknown:
      break;
  }
  return "unknown";
}

std::string bays_to_csv(const BayLayout& bays) {
  std::ostringstream out;
  out << kBaysCsvHeader << "\n";
  for (size_t k = 0; k < bays.bays.size(); ++k) {
    const Bay& b = bays.bays[k];
    out << k << "," << b.row;
    for (double v : {b.box.pose.x, b.box.pose.y, b.box.pose.theta, b.box.length_m, b.box.width_m}) {
      out << ",";
      write_shortest(out, v);
    }
    out << ","
        << (b.state == BayState::kOccupied ? "1"
            : b.state == BayState::kFree   ? "0"
                                           : "")
        << ",";
    if (b.vehicle_id >= 0) out << b.vehicle_id;
    out << "\n";
  }
  return out.str();
}

ojson bays_to_geojson(const BayLayout& bays) {
  ojson features = ojson::array();
  for (size_t k = 0; k < bays.bays.size(); ++k) {
    const Bay& b = bays.bays[k];
    ojson ring = ojson::array();
    for (const auto& p : b.box.corners()) ring.push_back({p.x(), p.y()});
    ring.push_back(ring.front());
    features.push_back(
        {{"type", "Feature"},
         {"geometry", {{"type", "Polygon"}, {"coordinates", ojson::array({ring})}}},
         {"properties",
          {{"bay", k},
           {"row", b.row},
           {"state", bay_state_name(b.state)},
           {"vehicle_id", b.vehicle_id >= 0 ? ojson(b.vehicle_id) : ojson(nullptr)}}}});
  }
  ojson rows = ojson::array();
  for (const auto& r : bays.rows) {
    rows.push_back({{"pitch_m", r.pitch_m},
                    {"axis_rad", r.axis_rad},
                    {"occupied", r.occupied},
                    {"free", r.free},
                    {"unknown", r.unknown}});
  }
  return {
      {"type", "FeatureCollection"},
      {"name", "parkmap bays"},
      {"parkmap_frame",
       {{"crs", "local metres: origin = pose of the first scan, x forward, y left (not WGS84)"}}},
      {"rows", rows},
      {"features", features}};
}

std::vector<std::string> export_bays(const std::string& dir, const BayLayout& bays) {
  const std::vector<std::string> paths = {dir + "/bays.csv", dir + "/bays.geojson"};
  const std::string texts[2] = {bays_to_csv(bays), bays_to_geojson(bays).dump(1) + "\n"};
  for (size_t k = 0; k < 2; ++k) {
    write_file_atomically(paths[k], [&](std::ostream& out) { out << texts[k]; });
  }
  return paths;
}

}  // namespace parkmap
