// Layout <-> JSON (schema in layout.h). Every error names the key by its path in the file.
#include <fstream>

#include "core/io/atomic_file.h"
#include "core/io/diagnostic.h"
#include "core/sim/layout.h"
#include "core/sim/layout_json_reader.h"

namespace parkmap {
namespace {

using layout_json::describe;
using layout_json::Reader;
using nlohmann::json;

constexpr double kBig = 1e5;  // metres: bound of any coordinate

Polyline read_polyline(Reader& r) {
  Polyline line;
  const json& pts = r.require("points");
  if (!pts.is_array() || pts.size() < 2) r.fail("points", "expected an array of >= 2 points");
  for (size_t i = 0; i < pts.size(); ++i) {
    line.points.push_back(r.to_point("points[" + std::to_string(i) + "]", pts[i]));
  }
  r.finish();
  return line;
}

template <class F>
void each(Reader& parent, const std::string& key, F&& f) {
  const json& arr = parent.array(key);
  for (size_t i = 0; i < arr.size(); ++i) {
    Reader r(arr[i], parent.path(key + "[" + std::to_string(i) + "]"), parent.file());
    f(r);
    r.finish();
  }
}

BayStyle parse_style(Reader& r) {
  const std::string s = r.string("style", "perpendicular");
  if (s == "perpendicular") return BayStyle::kPerpendicular;
  if (s == "angled") return BayStyle::kAngled;
  if (s == "parallel") return BayStyle::kParallel;
  r.fail("style", "expected \"perpendicular\", \"angled\" or \"parallel\", got \"" + s + "\"");
}

const char* style_name(BayStyle s) {
  switch (s) {
    case BayStyle::kAngled:
      return "angled";
    case BayStyle::kParallel:
      return "parallel";
    default:
      return "perpendicular";
  }
}

// A "cars" object (the layout's or a row's): keys it leaves out keep `base`'s values.
CarPopulation read_population(const json& j, const std::string& where, const std::string& file,
                              CarPopulation c) {
  Reader r(j, where, file);
  r.range("length_m", c.length_min_m, c.length_max_m, 2.0, 12.0);
  r.range("width_m", c.width_min_m, c.width_max_m, 1.0, 4.0);
  c.corner_radius_m = r.number("corner_radius_m", c.corner_radius_m, 0.0, 1.0);
  c.position_jitter_m = r.number("position_jitter_m", c.position_jitter_m, 0.0, 1.0);
  c.angle_jitter_rad =
      deg2rad(r.number("angle_jitter_deg", rad2deg(c.angle_jitter_rad), 0.0, 20.0));
  c.dark_fraction = r.number("dark_fraction", c.dark_fraction, 0.0, 1.0);
  r.finish();
  return c;
}

json population_json(const CarPopulation& c) {
  return {{"length_m", {c.length_min_m, c.length_max_m}},
          {"width_m", {c.width_min_m, c.width_max_m}},
          {"corner_radius_m", c.corner_radius_m},
          {"position_jitter_m", c.position_jitter_m},
          {"angle_jitter_deg", rad2deg(c.angle_jitter_rad)},
          {"dark_fraction", c.dark_fraction}};
}

json point_json(const Eigen::Vector2d& p) { return json::array({p.x(), p.y()}); }

json polyline_json(const Polyline& l) {
  json pts = json::array();
  for (const auto& p : l.points) pts.push_back(point_json(p));
  return {{"points", pts}};
}

}  // namespace

ParkingRow ParkingRow::of_style(BayStyle style) {
  ParkingRow row;
  row.style = style;
  switch (style) {
    case BayStyle::kPerpendicular:
      row.car_angle_rad = kPi / 2.0;
      row.pitch_m = 2.5;
      break;
    case BayStyle::kAngled:
      row.car_angle_rad = deg2rad(60.0);
      row.pitch_m = 2.5 / std::sin(row.car_angle_rad);
      break;
    case BayStyle::kParallel:
      row.car_angle_rad = 0.0;
      row.pitch_m = 6.0;
      row.back_gap_m = 0.2;
      break;
  }
  return row;
}

Layout layout_from_json(const json& j, const std::string& what) {
  Reader top(j, "", what);
  Layout layout;
  const json* format = top.get("format");
  if (format && (!format->is_string() || *format != kLayoutFormat)) {
    top.fail("format", std::string("expected \"") + kLayoutFormat + "\", got " + describe(*format));
  }
  layout.name = top.string("name", "");
  layout.description = top.string("description", "");

  if (const json* cars = top.get("cars")) layout.cars = read_population(*cars, "cars", what, {});

  each(top, "rows", [&](Reader& r) {
    const BayStyle style = parse_style(r);
    ParkingRow row = ParkingRow::of_style(style);
    row.start = r.point("start");
    row.heading_rad = deg2rad(r.number("heading_deg", 0.0, -360.0, 360.0));
    if (!r.get("bays")) r.fail("bays", "missing (required)");
    row.bays = r.integer("bays", 1, 1, 1000);
    const double default_angle = rad2deg(row.car_angle_rad);
    const double angle_deg = r.number("angle_deg", default_angle, 0.0, 90.0);
    if (style == BayStyle::kAngled && (angle_deg < 20.0 || angle_deg > 80.0)) {
      r.fail("angle_deg",
             "expected 20 to 80 degrees for angled bays, got " + Reader::fmt(angle_deg));
    }
    if (style != BayStyle::kAngled && std::abs(angle_deg - default_angle) > 1e-6) {
      r.fail("angle_deg", std::string("only angled rows take an angle (") + style_name(style) +
                              " rows are " + Reader::fmt(default_angle) + " deg)");
    }
    row.car_angle_rad = deg2rad(angle_deg);
    if (style == BayStyle::kAngled) row.pitch_m = 2.5 / std::sin(row.car_angle_rad);
    row.pitch_m = r.number("pitch_m", row.pitch_m, 1.0, 20.0);
    const std::string side = r.string("side", "left");
    if (side != "left" && side != "right") {
      r.fail("side", "expected \"left\" or \"right\", got \"" + side + "\"");
    }
    row.side = side == "left" ? +1 : -1;
    row.occupancy = r.number("occupancy", row.occupancy, 0.0, 1.0);
    row.back_gap_m = r.number("back_gap_m", row.back_gap_m, 0.0, 5.0);
    row.kerb = r.boolean("kerb", row.kerb);
    // Keys the row's population leaves out keep the layout's values (read above).
    if (const json* cars = r.get("cars"))
      row.cars = read_population(*cars, r.path("cars"), what, layout.cars);
    layout.rows.push_back(row);
  });

  each(top, "vehicles", [&](Reader& r) {
    FixedVehicle v;
    v.box.pose =
        Pose2(r.required_number("x_m", -kBig, kBig), r.required_number("y_m", -kBig, kBig), 0.0);
    v.box.pose.theta = normalize_axis(deg2rad(r.number("theta_deg", 0.0, -360.0, 360.0)));
    v.box.length_m = r.number("length_m", 4.5, 2.0, 12.0);
    v.box.width_m = r.number("width_m", 1.8, 1.0, 4.0);
    v.dark = r.boolean("dark", false);
    layout.vehicles.push_back(v);
  });
  each(top, "walls", [&](Reader& r) { layout.walls.push_back(read_polyline(r)); });
  each(top, "kerbs", [&](Reader& r) { layout.kerbs.push_back(read_polyline(r)); });
  each(top, "pillars", [&](Reader& r) {
    Pillar p;
    p.centre = r.point("at");
    p.size_m = r.number("size_m", p.size_m, 0.05, 5.0);
    const std::string shape = r.string("shape", "square");
    if (shape != "square" && shape != "round") {
      r.fail("shape", "expected \"square\" or \"round\", got \"" + shape + "\"");
    }
    p.round = shape == "round";
    layout.pillars.push_back(p);
  });
  each(top, "trees", [&](Reader& r) {
    Tree t;
    t.centre = r.point("at");
    t.radius_m = r.number("radius_m", t.radius_m, 0.02, 3.0);
    layout.trees.push_back(t);
  });

  {
    Reader r(top.require("path"), "path", what);
    DrivePath& p = layout.path;
    const json& wps = r.require("waypoints");
    if (!wps.is_array() || wps.size() < 2)
      r.fail("waypoints", "expected an array of >= 2 waypoints");
    for (size_t i = 0; i < wps.size(); ++i) {
      Reader w(wps[i], r.path("waypoints[" + std::to_string(i) + "]"), what);
      Waypoint wp;
      wp.position = w.point("at");
      wp.speed_mps = w.number("speed_mps", wp.speed_mps, 0.1, 30.0);
      w.finish();
      p.waypoints.push_back(wp);
    }
    p.turn_radius_m = r.number("turn_radius_m", p.turn_radius_m, 0.5, 100.0);
    p.max_lateral_accel_mps2 =
        r.number("max_lateral_accel_mps2", p.max_lateral_accel_mps2, 0.1, 10.0);
    p.loop = r.boolean("loop", p.loop);
    r.finish();
  }
  top.finish();
  return layout;
}

json layout_to_json(const Layout& layout) {
  json j = {{"format", kLayoutFormat},
            {"name", layout.name},
            {"description", layout.description},
            {"cars", population_json(layout.cars)}};
  json rows = json::array();
  for (const auto& r : layout.rows) {
    json row = {{"start", point_json(r.start)},
                {"heading_deg", rad2deg(r.heading_rad)},
                {"bays", r.bays},
                {"style", style_name(r.style)},
                {"angle_deg", rad2deg(r.car_angle_rad)},
                {"pitch_m", r.pitch_m},
                {"side", r.side > 0 ? "left" : "right"},
                {"occupancy", r.occupancy},
                {"back_gap_m", r.back_gap_m},
                {"kerb", r.kerb}};
    if (r.cars) row["cars"] = population_json(*r.cars);
    rows.push_back(row);
  }
  j["rows"] = rows;
  json vehicles = json::array();
  for (const auto& v : layout.vehicles) {
    vehicles.push_back({{"x_m", v.box.pose.x},
                        {"y_m", v.box.pose.y},
                        {"theta_deg", rad2deg(v.box.pose.theta)},
                        {"length_m", v.box.length_m},
                        {"width_m", v.box.width_m},
                        {"dark", v.dark}});
  }
  j["vehicles"] = vehicles;
  json walls = json::array(), kerbs = json::array(), pillars = json::array(), trees = json::array();
  for (const auto& w : layout.walls) walls.push_back(polyline_json(w));
  for (const auto& k : layout.kerbs) kerbs.push_back(polyline_json(k));
  for (const auto& p : layout.pillars) {
    pillars.push_back({{"at", point_json(p.centre)},
                       {"size_m", p.size_m},
                       {"shape", p.round ? "round" : "square"}});
  }
  for (const auto& t : layout.trees) {
    trees.push_back({{"at", point_json(t.centre)}, {"radius_m", t.radius_m}});
  }
  j["walls"] = walls;
  j["kerbs"] = kerbs;
  j["pillars"] = pillars;
  j["trees"] = trees;
  json wps = json::array();
  for (const auto& w : layout.path.waypoints) {
    wps.push_back({{"at", point_json(w.position)}, {"speed_mps", w.speed_mps}});
  }
  j["path"] = {{"waypoints", wps},
               {"turn_radius_m", layout.path.turn_radius_m},
               {"max_lateral_accel_mps2", layout.path.max_lateral_accel_mps2},
               {"loop", layout.path.loop}};
  return j;
}

Layout load_layout_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open layout file " + path);
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(Diagnostic{path, 0, static_cast<int64_t>(e.byte),
                                std::string("invalid JSON: ") + e.what()});
  }
  return layout_from_json(j, path);
}

void save_layout_file(const std::string& path, const Layout& layout) {
  write_file_atomically(path,
                        [&](std::ostream& out) { out << layout_to_json(layout).dump(2) << "\n"; });
}

}  // namespace parkmap
