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
    OrientedBox box;
    box.pose = Pose2(number_at(v, "x_m", where), number_at(v, "y_m", where), 0.0);
    box.pose.theta = normalize_axis(number_at(v, "theta_rad", where));
    box.length_m = number_at(v, "length_m", where);
    box.width_m = number_at(v, "width_m", where);
    if (!(box.length_m > 0.0) || !(box.width_m > 0.0)) {
      throw InputError(where + ": expected positive length_m and width_m");
    }
    VehicleClass cls = classify_vehicle(nullptr, box.length_m);  // a file without classes
    if (const auto c = v.find("class"); c != v.end()) {
      const auto parsed =
          c->is_string() ? parse_vehicle_class(c->get<std::string>()) : std::nullopt;
      if (!parsed) {
        throw InputError(where + ".class: expected \"car\" or \"van\", got " + c->dump());
      }
      cls = *parsed;
    }
    truth.vehicles.push_back(box);
    truth.classes.push_back(cls);
  }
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
                    "\"width_m\": %.4f, \"class\": \"%s\"}",
                    k ? "," : "", b.pose.x, b.pose.y, normalize_axis(b.pose.theta), b.length_m,
                    b.width_m, vehicle_class_name(truth_class(truth, k)));
      out << buf;
    }
    out << "\n ],\n \"trajectory\": [";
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
