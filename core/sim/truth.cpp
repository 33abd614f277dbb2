#include "core/sim/truth.h"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/io/atomic_file.h"
#include "core/io/diagnostic.h"

namespace parkmap {
namespace {

using nlohmann::json;

double number_at(const json& obj, const char* key, const std::string& where) {
  const auto it = obj.find(key);
  if (it == obj.end()) throw InputError(where + ": missing key \"" + key + "\"");
  if (!it->is_number()) {
    throw InputError(where + "." + key + ": expected a number, got " + it->type_name());
  }
  return it->get<double>();
}

OrientedBox box_at(const json& v, const std::string& where) {
  OrientedBox box;
  box.pose = Pose2(number_at(v, "x_m", where), number_at(v, "y_m", where), 0.0);
  box.pose.theta = normalize_axis(number_at(v, "theta_rad", where));
  box.length_m = number_at(v, "length_m", where);
  box.width_m = number_at(v, "width_m", where);
  if (!(box.length_m > 0.0) || !(box.width_m > 0.0)) {
    throw InputError(where + ": expected positive length_m and width_m");
  }
  return box;
}

// An integer in [lo, hi] at obj[key].
int index_at(const json& obj, const char* key, int lo, int hi, const std::string& where) {
  const double v = number_at(obj, key, where);
  if (v != static_cast<double>(static_cast<int64_t>(v)) || v < lo || v > hi) {
    throw InputError(where + "." + key + ": expected an integer from " + std::to_string(lo) +
                     " to " + std::to_string(hi) + ", got " + obj[key].dump());
  }
  return static_cast<int>(v);
}

int index_of(const json& v, int lo, int hi, const std::string& where) {
  if (!v.is_number_integer() || v.get<int64_t>() < lo || v.get<int64_t>() > hi) {
    throw InputError(where + ": expected an integer from " + std::to_string(lo) + " to " +
                     std::to_string(hi) + ", got " + v.dump());
  }
  return v.get<int>();
}

const json& array_at(const json& obj, const char* key, const std::string& where) {
  const auto it = obj.find(key);
  if (it == obj.end() || !it->is_array()) {
    throw InputError(where + ": expected a \"" + key + "\" array");
  }
  return *it;
}

std::vector<TruthBay> bays_from(const json& j, int vehicles, const std::string& path) {
  std::vector<TruthBay> bays;
  size_t i = 0;
  for (const auto& b : array_at(j, "bays", path)) {
    const std::string where = path + ": bays[" + std::to_string(i++) + "]";
    if (!b.is_object()) throw InputError(where + ": expected an object");
    TruthBay bay;
    bay.box = box_at(b, where);
    bay.row = index_at(b, "row", 0, 1 << 20, where);
    bay.index = index_at(b, "bay", 0, 1 << 20, where);
    bay.vehicle = index_at(b, "vehicle", -1, vehicles - 1, where);
    bays.push_back(bay);
  }
  return bays;
}

TruthRevisit revisit_from(const json& r, int vehicles, const std::string& path) {
  const std::string where = path + ": revisit";
  if (!r.is_object()) throw InputError(where + ": expected an object");
  TruthRevisit out;
  if (const auto of = r.find("of"); of != r.end() && of->is_string())
    out.of = of->get<std::string>();
  out.churn = number_at(r, "churn", where);
  out.churn_seed = static_cast<uint64_t>(index_at(r, "churn_seed", 0, INT32_MAX, where));
  const int any = INT32_MAX;
  size_t k = 0;
  for (const auto& p : array_at(r, "stayed", where)) {
    const std::string at = where + ".stayed[" + std::to_string(k++) + "]";
    if (!p.is_array() || p.size() != 2) throw InputError(at + ": expected [i_first, i]");
    out.stayed.emplace_back(index_of(p[0], 0, any, at), index_of(p[1], 0, vehicles - 1, at));
  }
  k = 0;
  for (const auto& v : array_at(r, "left", where)) {
    out.left.push_back(index_of(v, 0, any, where + ".left[" + std::to_string(k++) + "]"));
  }
  k = 0;
  for (const auto& v : array_at(r, "arrived", where)) {
    out.arrived.push_back(
        index_of(v, 0, vehicles - 1, where + ".arrived[" + std::to_string(k++) + "]"));
  }
  return out;
}

}  // namespace

VehicleClass truth_class(const Truth& truth, size_t i) {
  if (i < truth.classes.size()) return truth.classes[i];
  return classify_vehicle(nullptr, truth.vehicles.at(i).length_m);
}

Truth load_truth_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open truth file " + path);
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(Diagnostic{path, 0, static_cast<int64_t>(e.byte),
                                std::string("invalid JSON: ") + e.what()});
  }
  if (!j.is_object()) throw InputError(path + ": expected a JSON object");
  if (!j.contains("format") || j["format"] != kTruthFormat) {
    throw InputError(path + ": expected \"format\": \"" + kTruthFormat + "\"");
  }
  Truth truth;
  for (const char* key : {"vehicles", "trajectory"}) {
    if (!j.contains(key) || !j[key].is_array()) {
      throw InputError(path + ": expected a \"" + key + "\" array");
    }
  }
  size_t i = 0;
  for (const auto& v : j["vehicles"]) {
    const std::string where = path + ": vehicles[" + std::to_string(i++) + "]";
    if (!v.is_object()) throw InputError(where + ": expected an object");
    const OrientedBox box = box_at(v, where);
    VehicleClass cls = classify_vehicle(nullptr, box.length_m);  // a file without classes
    if (const auto c = v.find("class"); c != v.end()) {
      const auto parsed =
          c->is_string() ? parse_vehicle_class(c->get<std::string>()) : std::nullopt;
      if (!parsed) {
        throw InputError(where + ".class: expected \"car\" or \"van\", got " + c->dump());
      }
      cls = *parsed;
    }
    bool dark = false;
    if (const auto d = v.find("dark"); d != v.end()) {
      if (!d->is_boolean()) throw InputError(where + ".dark: expected true or false");
      dark = d->get<bool>();
    }
    truth.vehicles.push_back(box);
    truth.classes.push_back(cls);
    truth.dark.push_back(dark ? 1 : 0);
  }
  const int vehicles = static_cast<int>(truth.vehicles.size());
  if (j.contains("bays")) truth.bays = bays_from(j, vehicles, path);
  if (j.contains("revisit")) truth.revisit = revisit_from(j["revisit"], vehicles, path);
  i = 0;
  for (const auto& p : j["trajectory"]) {
    const std::string where = path + ": trajectory[" + std::to_string(i++) + "]";
    if (!p.is_object()) throw InputError(where + ": expected an object");
    truth.trajectory.push_back(TimedPose{
        number_at(p, "t_s", where), Pose2(number_at(p, "x_m", where), number_at(p, "y_m", where),
                                          number_at(p, "theta_rad", where))});
  }
  return truth;
}

namespace {

json revisit_json(const Truth& truth) {
  const TruthRevisit& r = *truth.revisit;
  json stayed = json::array(), empty = json::array();
  for (const auto& [first, now] : r.stayed) stayed.push_back({first, now});
  for (size_t k = 0; k < truth.bays.size(); ++k) {
    if (truth.bays[k].vehicle < 0) empty.push_back(k);
  }
  return {{"of", r.of},         {"churn", r.churn}, {"churn_seed", r.churn_seed},
          {"stayed", stayed},   {"left", r.left},   {"arrived", r.arrived},
          {"empty_bays", empty}};
}

}  // namespace

void save_truth_file(const std::string& path, const Truth& truth) {
  // Written by hand rather than json::dump so that 20,000-pose trajectories stay one compact
  // line per pose with fixed precision (mm / 0.1 mrad are far below any accuracy bar).
  write_file_atomically(path, [&](std::ostream& out) {
    char buf[200];
    out << "{\"format\": \"" << kTruthFormat << "\",\n"
        << " \"frame\": \"origin = true robot pose at the first scan\",\n \"vehicles\": [";
    for (size_t k = 0; k < truth.vehicles.size(); ++k) {
      const OrientedBox& b = truth.vehicles[k];
      std::snprintf(buf, sizeof buf,
                    "%s\n  {\"x_m\": %.4f, \"y_m\": %.4f, \"theta_rad\": %.6f, \"length_m\": %.4f, "
                    "\"width_m\": %.4f, \"class\": \"%s\"%s}",
                    k ? "," : "", b.pose.x, b.pose.y, normalize_axis(b.pose.theta), b.length_m,
                    b.width_m, vehicle_class_name(truth_class(truth, k)),
                    k < truth.dark.size() && truth.dark[k] ? ", \"dark\": true" : "");
      out << buf;
    }
    out << "\n ],\n \"bays\": [";
    for (size_t k = 0; k < truth.bays.size(); ++k) {
      const TruthBay& b = truth.bays[k];
      std::snprintf(buf, sizeof buf,
                    "%s\n  {\"row\": %d, \"bay\": %d, \"x_m\": %.4f, \"y_m\": %.4f, "
                    "\"theta_rad\": %.6f, \"length_m\": %.4f, \"width_m\": %.4f, "
                    "\"occupied\": %s, \"vehicle\": %d}",
                    k ? "," : "", b.row, b.index, b.box.pose.x, b.box.pose.y,
                    normalize_axis(b.box.pose.theta), b.box.length_m, b.box.width_m,
                    b.vehicle >= 0 ? "true" : "false", b.vehicle);
      out << buf;
    }
    if (truth.revisit)
      out << "\n ],\n \"revisit\": " << revisit_json(truth).dump() << ",";
    else
      out << "\n ],";
    out << "\n \"trajectory\": [";
    for (size_t k = 0; k < truth.trajectory.size(); ++k) {
      const TimedPose& p = truth.trajectory[k];
      std::snprintf(buf, sizeof buf,
                    "%s\n  {\"t_s\": %.6f, \"x_m\": %.5f, \"y_m\": %.5f, \"theta_rad\": %.7f}",
                    k ? "," : "", p.t_s, p.pose.x, p.pose.y, p.pose.theta);
      out << buf;
    }
    out << "\n ]\n}\n";
  });
}

}  // namespace parkmap
