#include "core/io/geojson_export.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

#include "core/geometry/angle.h"
#include "core/io/atomic_file.h"

namespace parkmap {

namespace {

using ojson = nlohmann::ordered_json;

// Rounds to 10^-decimals; dividing by the exact power of ten gives the double nearest to the
// decimal value, so it prints short (5.9, not 5.8999999999999995).
double round_to(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(v * scale) / scale;
}

// Converts world-frame points to GeoJSON positions and tracks the bounding box.
class Positions {
 public:
  explicit Positions(const std::optional<GeoOrigin>& origin) : origin_(origin) {}

  Eigen::Vector2d position(const Eigen::Vector2d& local_m) {
    Eigen::Vector2d p;
    if (origin_) {
      const LatLon ll = local_to_wgs84(*origin_, local_m);
      p = {round_to(ll.lon_deg, 9), round_to(ll.lat_deg, 9)};  // lon first (RFC 7946 3.1.1)
    } else {
      p = {round_to(local_m.x(), 6), round_to(local_m.y(), 6)};
    }
    lo_ = lo_.cwiseMin(p);
    hi_ = hi_.cwiseMax(p);
    return p;
  }
  static ojson json(const Eigen::Vector2d& p) { return ojson::array({p.x(), p.y()}); }
  bool empty() const { return lo_.x() > hi_.x(); }
  ojson bbox() const { return ojson::array({lo_.x(), lo_.y(), hi_.x(), hi_.y()}); }

 private:
  std::optional<GeoOrigin> origin_;
  Eigen::Vector2d lo_ = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi_ = Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity());
};

// Exterior ring: closed and counter-clockwise in the output coordinates (right-hand rule).
ojson exterior_ring(std::vector<Eigen::Vector2d> pts) {
  double twice_area = 0.0;
  for (size_t i = 0; i < pts.size(); ++i) {
    const auto& a = pts[i];
    const auto& b = pts[(i + 1) % pts.size()];
    twice_area += a.x() * b.y() - b.x() * a.y();
  }
  if (twice_area < 0.0) std::reverse(pts.begin(), pts.end());
  ojson ring = ojson::array();
  for (const auto& p : pts) ring.push_back(Positions::json(p));
  ring.push_back(Positions::json(pts.front()));
  return ring;
}

double sigma(double variance) { return std::sqrt(std::max(0.0, variance)); }

ojson vehicle_feature(const MapVehicle& v, Positions& pos, const std::optional<GeoOrigin>& o) {
  std::vector<Eigen::Vector2d> corners;
  for (const auto& c : v.box().corners()) corners.push_back(pos.position(c));
  ojson props = {{"kind", "vehicle"},
                 {"id", v.id},
                 {"x_m", v.pose.x},
                 {"y_m", v.pose.y},
                 {"theta_rad", v.pose.theta},
                 {"length_m", v.length_m},
                 {"width_m", v.width_m},
                 {"length_std_m", v.length_std_m},
                 {"width_std_m", v.width_std_m},
                 {"class", to_string(v.size_class)},
                 {"support", v.support},
                 {"observations", v.observations},
                 {"first_seen_s", v.first_seen_s},
                 {"last_seen_s", v.last_seen_s},
                 {"sigma_x_m", sigma(v.cov(0, 0))},
                 {"sigma_y_m", sigma(v.cov(1, 1))},
                 {"sigma_theta_rad", sigma(v.cov(2, 2))}};
  if (o) {
    // theta is counter-clockwise from local +x, the heading clockwise from north.
    const double bearing = std::fmod(o->heading_deg - rad2deg(v.pose.theta), 180.0);
    props["axis_bearing_deg"] = round_to(bearing < 0.0 ? bearing + 180.0 : bearing, 6);
  }
  return {
      {"type", "Feature"},
      {"id", v.id},
      {"geometry", {{"type", "Polygon"}, {"coordinates", ojson::array({exterior_ring(corners)})}}},
      {"properties", props}};
}

// A tree (point landmark, issue 10): a Point at its centre.
ojson tree_feature(const MapTree& t, Positions& pos) {
  return {
      {"type", "Feature"},
      {"id", t.id},
      {"geometry", {{"type", "Point"}, {"coordinates", Positions::json(pos.position(t.position))}}},
      {"properties",
       {{"kind", "tree"},
        {"id", t.id},
        {"x_m", t.position.x()},
        {"y_m", t.position.y()},
        {"diameter_m", t.diameter_m},
        {"observations", t.observations},
        {"first_seen_s", t.first_seen_s},
        {"last_seen_s", t.last_seen_s},
        {"sigma_x_m", sigma(t.cov(0, 0))},
        {"sigma_y_m", sigma(t.cov(1, 1))}}}};
}

ojson trajectory_feature(const Trajectory& t, Positions& pos) {
  ojson line = ojson::array();
  for (const auto& tp : t) line.push_back(Positions::json(pos.position(tp.pose.translation())));
  return {{"type", "Feature"},
          {"geometry", {{"type", "LineString"}, {"coordinates", line}}},
          {"properties",
           {{"kind", "trajectory"},
            {"poses", t.size()},
            {"t_start_s", t.front().t_s},
            {"t_end_s", t.back().t_s}}}};
}

}  // namespace

ojson map_to_geojson(const VehicleMap& map, const std::optional<GeoOrigin>& origin) {
  Positions pos(origin);
  ojson features = ojson::array();
  for (const auto& v : map.vehicles) features.push_back(vehicle_feature(v, pos, origin));
  for (const auto& t : map.trees) features.push_back(tree_feature(t, pos));
  if (map.trajectory.size() >= 2) features.push_back(trajectory_feature(map.trajectory, pos));
  ojson fc = {
      {"type", "FeatureCollection"},
      {"name", map.source_log.empty() ? "parkmap map" : "parkmap map of " + map.source_log}};
  if (origin) {
    fc["parkmap_frame"] = {{"crs", "WGS84 (RFC 7946)"},
                           {"origin_lat_deg", origin->lat_deg},
                           {"origin_lon_deg", origin->lon_deg},
                           {"origin_heading_deg", origin->heading_deg}};
  } else {
    fc["parkmap_frame"] = {{"crs",
                            "local metres: origin = pose of the first scan, x forward, "
                            "y left (not WGS84)"}};
  }
  if (!pos.empty()) fc["bbox"] = pos.bbox();
  fc["features"] = features;
  return fc;
}

void export_geojson(const std::string& path, const VehicleMap& map,
                    const std::optional<GeoOrigin>& origin) {
  const std::string text = map_to_geojson(map, origin).dump(1) + "\n";
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace parkmap
