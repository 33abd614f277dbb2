#include "core/io/changes_export.h"

#include <algorithm>
#include <sstream>

#include "core/io/atomic_file.h"
#include "core/io/export_style.h"
#include "core/io/map_extent.h"
#include "core/io/text_fields.h"

namespace parkmap {
namespace {

using ojson = nlohmann::ordered_json;
using export_style::Rgb;

struct ChangeStyle {
  Rgb fill, stroke;
  bool dashed;
};

ChangeStyle style_of(Change c) {
  switch (c) {
    case Change::kLeft:
      return {{244, 170, 170}, {200, 30, 30}, false};
    case Change::kArrived:
      return {{170, 220, 170}, {30, 140, 30}, false};
    case Change::kMoved:
      return {{250, 214, 150}, {220, 140, 0}, false};
    case Change::kUnchanged:
      return {{210, 210, 210}, {110, 110, 110}, false};
    case Change::kUnobserved:
      break;
  }
  return {{240, 240, 240}, {170, 170, 170}, true};
}

OrientedBox box_of(const MapChange& c) { return {c.pose, c.length_m, c.width_m}; }

ojson id_or_null(int id) { return id >= 0 ? ojson(id) : ojson(nullptr); }

}  // namespace

std::string changes_to_csv(const MapDiff& diff) {
  std::ostringstream out;
  out << kChangesCsvHeader << "\n";
  for (const auto& c : diff.changes) {
    out << change_name(c.change) << ",";
    if (c.id_a >= 0) out << c.id_a;
    out << ",";
    if (c.id_b >= 0) out << c.id_b;
    out << ",";
    write_shortest(out, c.pose.x);
    out << ",";
    write_shortest(out, c.pose.y);
    out << ",";
    write_shortest(out, c.pose.theta);
    out << ",";
    write_shortest(out, c.confidence);
    out << "\n";
  }
  return out.str();
}

ojson changes_to_geojson(const MapDiff& diff) {
  ojson features = ojson::array();
  for (const auto& c : diff.changes) {
    ojson ring = ojson::array();
    for (const auto& p : box_of(c).corners()) ring.push_back({p.x(), p.y()});
    ring.push_back(ring.front());
    features.push_back({{"type", "Feature"},
                        {"geometry", {{"type", "Polygon"}, {"coordinates", ojson::array({ring})}}},
                        {"properties",
                         {{"change", change_name(c.change)},
                          {"id_a", id_or_null(c.id_a)},
                          {"id_b", id_or_null(c.id_b)},
                          {"x_m", c.pose.x},
                          {"y_m", c.pose.y},
                          {"theta_rad", c.pose.theta},
                          {"confidence", c.confidence}}}});
  }
  ojson counts = ojson::object();
  for (int k = 0; k < kChangeKinds; ++k) {
    counts[change_name(static_cast<Change>(k))] = diff.count(static_cast<Change>(k));
  }
  return {
      {"type", "FeatureCollection"},
      {"name", "parkmap changes"},
      {"parkmap_frame",
       {{"crs", "local metres: origin = pose of the first scan, x forward, y left (not WGS84)"}}},
      {"counts", counts},
      {"features", features}};
}

std::string change_counts(const MapDiff& diff) {
  std::string s;
  for (int k = 0; k < kChangeKinds; ++k) {
    const Change c = static_cast<Change>(k);
    s += (k ? " " : "") + std::string(change_name(c)) + "=" + std::to_string(diff.count(c));
  }
  return s;
}

std::string changes_to_svg(const MapDiff& diff, double px_per_m) {
  VehicleMap boxes;  // the extent of every drawn box
  for (const auto& c : diff.changes) {
    MapVehicle v;
    v.pose = c.pose;
    v.length_m = c.length_m;
    v.width_m = c.width_m;
    boxes.vehicles.push_back(v);
  }
  const PixelMapping px{map_extent(boxes, {}, 3.0), px_per_m};
  const std::string w = fixed_decimals(px.width_px(), 1), h = fixed_decimals(px.height_px(), 1);
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << w << "\" height=\""
    << h << "\" viewBox=\"0 0 " << w << " " << h << "\">\n"
    << "<title>parkmap changes: " << change_counts(diff) << "</title>\n"
    << "<rect id=\"background\" x=\"0\" y=\"0\" width=\"" << w << "\" height=\"" << h
    << "\" fill=\"" << export_style::kBackground.hex() << "\"/>\n";
  for (size_t k = 0; k < diff.changes.size(); ++k) {
    const MapChange& c = diff.changes[k];
    const ChangeStyle s = style_of(c.change);
    std::string points;
    for (const auto& p : box_of(c).corners()) {
      const Eigen::Vector2d q = px.to_px(p);
      points += (points.empty() ? "" : " ") + fixed_decimals(q.x()) + "," + fixed_decimals(q.y());
    }
    o << "<g id=\"change-" << k << "\" class=\"" << change_name(c.change) << "\"><polygon points=\""
      << points << "\" fill=\"" << s.fill.hex() << "\" stroke=\"" << s.stroke.hex()
      << "\" stroke-width=\"1.5\"" << (s.dashed ? " stroke-dasharray=\"4,3\"" : "") << "/>";
    const Eigen::Vector2d t = px.to_px(c.pose.translation());
    o << "<text x=\"" << fixed_decimals(t.x()) << "\" y=\"" << fixed_decimals(t.y())
      << "\" font-size=\"10\" text-anchor=\"middle\" fill=\"" << export_style::kText.hex() << "\">"
      << (c.id_a >= 0 ? std::to_string(c.id_a) : "") << (c.id_a >= 0 && c.id_b >= 0 ? "/" : "")
      << (c.id_b >= 0 ? std::to_string(c.id_b) : "") << "</text></g>\n";
  }
  o << "<g id=\"legend\">";
  for (int k = 0; k < kChangeKinds; ++k) {
    const Change c = static_cast<Change>(k);
    const ChangeStyle s = style_of(c);
    const int y = 8 + 16 * k;
    o << "<rect x=\"8\" y=\"" << y << "\" width=\"12\" height=\"12\" fill=\"" << s.fill.hex()
      << "\" stroke=\"" << s.stroke.hex() << "\"/><text x=\"26\" y=\"" << y + 10
      << "\" font-size=\"12\" fill=\"" << export_style::kText.hex() << "\">" << change_name(c)
      << " " << diff.count(c) << "</text>";
  }
  o << "</g>\n</svg>\n";
  return o.str();
}

std::vector<std::string> export_changes(const std::string& dir, const MapDiff& diff) {
  const std::vector<std::string> paths = {dir + "/changes.csv", dir + "/changes.geojson",
                                          dir + "/changes.svg"};
  const std::string texts[3] = {changes_to_csv(diff), changes_to_geojson(diff).dump(1) + "\n",
                                changes_to_svg(diff)};
  for (size_t k = 0; k < 3; ++k) {
    write_file_atomically(paths[k], [&](std::ostream& out) { out << texts[k]; });
  }
  return paths;
}

}  // namespace parkmap
