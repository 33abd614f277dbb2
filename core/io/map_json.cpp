#include "core/io/map_json.h"

#include <fstream>

#include "core/io/atomic_file.h"
#include "core/io/diagnostic.h"
#include "core/io/params_json.h"

namespace parkmap {

using nlohmann::json;

json map_to_json(const VehicleMap& map) {
  json vehicles = json::array();
  for (const auto& v : map.vehicles) {
    json cov = json::array();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) cov.push_back(v.cov(r, c));
    }
    vehicles.push_back({{"id", v.id},
                        {"x_m", v.pose.x},
                        {"y_m", v.pose.y},
                        {"theta_rad", v.pose.theta},
                        {"length_m", v.length_m},
                        {"width_m", v.width_m},
                        {"length_std_m", v.length_std_m},
                        {"width_std_m", v.width_std_m},
                        {"length_measured", v.length_measured},
                        {"width_measured", v.width_measured},
                        {"class", to_string(v.size_class)},
                        {"cov", cov},
                        {"support", v.support},
                        {"observations", v.observations},
                        {"first_seen_s", v.first_seen_s},
                        {"last_seen_s", v.last_seen_s}});
  }
  json out = {
      {"format", kMapFormat},
      {"frame", "origin = pose of the first scan"},
      {"vehicle_model",
       {{"length_m", map.params.vehicle.length_m}, {"width_m", map.params.vehicle.width_m}}},
      {"vehicles", vehicles},
      {"params", params_to_json(map.params)},
      {"source", {{"log", map.source_log}, {"scans", map.source_scans}}}};
  // Point landmarks (issue 10): "trees" only when there are any, so vehicle maps are unchanged.
  if (!map.trees.empty()) {
    json trees = json::array();
    for (const auto& t : map.trees) {
      trees.push_back({{"id", t.id},
                       {"x_m", t.position.x()},
                       {"y_m", t.position.y()},
                       {"diameter_m", t.diameter_m},
                       {"cov", {t.cov(0, 0), t.cov(0, 1), t.cov(1, 0), t.cov(1, 1)}},
                       {"observations", t.observations},
                       {"first_seen_s", t.first_seen_s},
                       {"last_seen_s", t.last_seen_s}});
    }
    out["trees"] = trees;
  }
  return out;
}

VehicleMap map_from_json(const json& j, const std::string& what) {
  auto fail = [&](const std::string& msg) { throw InputError(what + ": " + msg); };
  if (!j.is_object()) fail("expected a JSON object");
  if (!j.contains("format") || j["format"] != kMapFormat) {
    fail(std::string("expected \"format\": \"") + kMapFormat + "\"");
  }
  VehicleMap map;
  if (j.contains("params")) {
    std::vector<std::string> errors;
    map.params = params_from_json(j["params"], errors);
    if (!errors.empty()) fail("params." + errors.front());
  }
  if (j.contains("source") && j["source"].is_object()) {
    map.source_log = j["source"].value("log", "");
    map.source_scans = j["source"].value("scans", int64_t{0});
  }
  if (!j.contains("vehicles") || !j["vehicles"].is_array()) fail("expected a \"vehicles\" array");
  int index = 0;
  for (const auto& jv : j["vehicles"]) {
    const std::string where = "vehicles[" + std::to_string(index++) + "]";
    try {
      MapVehicle v;
      v.id = jv.at("id").get<int>();
      v.pose = Pose2(jv.at("x_m").get<double>(), jv.at("y_m").get<double>(), 0.0);
      v.pose.theta = jv.at("theta_rad").get<double>();
      v.length_m = jv.value("length_m", map.params.vehicle.length_m);
      v.width_m = jv.value("width_m", map.params.vehicle.width_m);
      // Sizes and classes (issue 19): optional, maps written before them read as unmeasured.
      v.length_std_m = jv.value("length_std_m", 0.0);
      v.width_std_m = jv.value("width_std_m", 0.0);
      v.length_measured = jv.value("length_measured", false);
      v.width_measured = jv.value("width_measured", false);
      if (jv.contains("class")) {
        const auto c = parse_size_class(jv.at("class").get<std::string>());
        if (!c) fail(where + ".class: expected \"car\", \"van\" or \"unknown\"");
        v.size_class = *c;
      }
      if (jv.contains("cov")) {
        const auto& c = jv.at("cov");
        if (!c.is_array() || c.size() != 9) fail(where + ".cov: expected 9 numbers");
        for (int k = 0; k < 9; ++k) v.cov(k / 3, k % 3) = c[static_cast<size_t>(k)].get<double>();
      }
      v.support = jv.value("support", 0.0);
      v.observations = jv.value("observations", 0);
      v.first_seen_s = jv.value("first_seen_s", 0.0);
      v.last_seen_s = jv.value("last_seen_s", 0.0);
      map.vehicles.push_back(v);
    } catch (const json::exception& e) {
      fail(where + ": " + e.what());
    }
  }
  if (j.contains("trees")) {
    if (!j["trees"].is_array()) fail("\"trees\": expected an array");
    index = 0;
    for (const auto& jt : j["trees"]) {
      const std::string where = "trees[" + std::to_string(index++) + "]";
      try {
        MapTree t;
        t.id = jt.at("id").get<int>();
        t.position = {jt.at("x_m").get<double>(), jt.at("y_m").get<double>()};
        t.diameter_m = jt.value("diameter_m", 0.0);
        if (jt.contains("cov")) {
          const auto& c = jt.at("cov");
          if (!c.is_array() || c.size() != 4) fail(where + ".cov: expected 4 numbers");
          for (int k = 0; k < 4; ++k) t.cov(k / 2, k % 2) = c[static_cast<size_t>(k)].get<double>();
        }
        t.observations = jt.value("observations", 0);
        t.first_seen_s = jt.value("first_seen_s", 0.0);
        t.last_seen_s = jt.value("last_seen_s", 0.0);
        map.trees.push_back(t);
      } catch (const json::exception& e) {
        fail(where + ": " + e.what());
      }
    }
  }
  return map;
}

VehicleMap load_map_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError("cannot open map file " + path);
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    // nlohmann's `byte` is 1-based (the count of bytes read); Diagnostic offsets are 0-based.
    throw InputError(Diagnostic{path, 0, static_cast<int64_t>(e.byte > 0 ? e.byte - 1 : 0),
                                std::string("invalid JSON: ") + e.what()});
  }
  return map_from_json(j, path);
}

void save_map_file(const std::string& path, const VehicleMap& map) {
  write_file_atomically(path, [&](std::ostream& out) { out << map_to_json(map).dump(2) << "\n"; });
}

}  // namespace parkmap
