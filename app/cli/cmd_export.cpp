// parkmap export MAP.json --out DIR [--formats json,csv,svg,png,geojson,grid]
//   [--origin LAT,LON,HEADING_DEG] [--png-px-per-m N] [--svg-px-per-m N] [--scan-points LOG]
//   [--trajectory CSV] [--log LOG | --no-grid]
// The occupancy grid (issue 18): built from --log LOG along the trajectory with map.json's
// grid.* params (core/grid/grid_builder.h), else read from grid.yaml beside MAP.json when there
// is one (`parkmap run` writes it). The grid format writes it as grid.png + grid.yaml; map.svg
// and map.png draw it under the vehicles. Without --formats, grid is written when there is a
// grid; asked for without one, it is an input error naming the grid.yaml looked for.
// A tree map (pipeline.landmarks = trees, issue 10) exports its trees in every format: csv also
// writes trees.csv, map.svg / map.png draw them as discs, map.geojson has a Point per tree.
#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>
#include <ostream>
#include <set>
#include <sstream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/grid/grid_builder.h"
#include "core/io/csv_export.h"
#include "core/io/diagnostic.h"
#include "core/io/geojson_export.h"
#include "core/io/grid_files.h"
#include "core/io/log_open.h"
#include "core/io/map_json.h"
#include "core/io/png_export.h"
#include "core/io/scan_points_export.h"
#include "core/io/svg_export.h"
#include "core/io/trajectory_csv.h"

namespace parkmap::cli {

namespace {

namespace fs = std::filesystem;

// Output file of each format, in the order they are written (csv: also trees.csv when the map
// has trees, core/io/csv_export.h).
const std::vector<std::pair<std::string, std::string>> kFormats = {
    {"json", "map.json"}, {"csv", "vehicles.csv"},    {"svg", "map.svg"},
    {"png", "map.png"},   {"geojson", "map.geojson"}, {"grid", "grid.yaml"}};
const char* kDefaultFormats = "json,csv,svg,png,geojson";

std::set<std::string> parse_formats(const std::string& list) {
  std::set<std::string> formats;
  std::stringstream s(list);
  std::string f;
  while (std::getline(s, f, ',')) {
    const bool known =
        std::any_of(kFormats.begin(), kFormats.end(), [&](const auto& k) { return k.first == f; });
    if (!known) {
      throw UsageError("--formats: unknown format '" + f +
                       "' (expected a comma-separated subset of json,csv,svg,png,geojson,grid)");
    }
    formats.insert(f);
  }
  if (formats.empty()) throw UsageError("--formats: expected at least one format");
  return formats;
}

double parse_number(const std::string& text, const std::string& what) {
  try {
    size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  throw UsageError(what + ": expected a number, got '" + text + "'");
}

GeoOrigin parse_origin(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream s(text);
  std::string p;
  while (std::getline(s, p, ',')) parts.push_back(p);
  if (parts.size() != 3) {
    throw UsageError("--origin: expected LAT,LON,HEADING_DEG (e.g. 45.1885,5.7245,90), got '" +
                     text + "'");
  }
  const GeoOrigin o{parse_number(parts[0], "--origin latitude"),
                    parse_number(parts[1], "--origin longitude"),
                    parse_number(parts[2], "--origin heading")};
  if (std::abs(o.lat_deg) > 90.0) throw UsageError("--origin: latitude must be in [-90, 90]");
  if (std::abs(o.lon_deg) > 180.0) throw UsageError("--origin: longitude must be in [-180, 180]");
  return o;
}

double resolution(const Args& args, const std::string& name, double fallback) {
  const double v = args.number(name, fallback);
  if (!(v > 0.0 && v <= 1000.0)) throw UsageError("--" + name + ": expected (0, 1000] px/m");
  return v;
}

// trajectory.csv (core/io/trajectory_csv.h); malformed lines are skipped and reported on `err`.
Trajectory read_trajectory(const std::string& path, std::ostream& err) {
  ReadStats stats;
  Trajectory t = load_trajectory_csv(path, &stats);
  if (stats.skipped > 0) {
    err << "parkmap export: skipped " << stats.skipped
        << " malformed trajectory line(s), first: " << stats.diagnostics.front().to_string()
        << "\n";
  }
  return t;
}

// The grid of --log LOG along the map's trajectory, else grid.yaml beside the map; null with
// --no-grid or when there is neither.
std::shared_ptr<const GridMap> find_grid(const Args& args, const VehicleMap& map,
                                         const fs::path& beside, std::ostream& err) {
  if (args.flag("no-grid")) return nullptr;
  if (auto log = args.value("log")) {
    if (map.trajectory.empty()) {
      throw InputError("--log needs the trajectory: no " + (beside / "trajectory.csv").string() +
                       " (give it with --trajectory CSV)");
    }
    auto source = open_log(*log);
    GridFromLog g = grid_from_log(*source, map.trajectory, map.vehicles, map.params.grid);
    if (g.scans_used == 0)
      throw InputError(*log + ": no scan lies within the trajectory's time span");
    if (g.scans_outside > 0) {
      err << "parkmap export: " << g.scans_outside << " scan(s) of " << *log
          << " lie outside the trajectory's time span and are not in the grid\n";
    }
    return std::make_shared<const GridMap>(std::move(g.grid));
  }
  const fs::path yaml = beside / "grid.yaml";
  if (!fs::exists(yaml)) return nullptr;
  return std::make_shared<const GridMap>(load_grid_files(yaml.string()));
}

}  // namespace

int cmd_export(const Argv& argv, std::ostream& out, std::ostream& err) {
  Args args(argv,
            {"out", "formats", "origin", "png-px-per-m", "svg-px-per-m", "scan-points",
             "trajectory", "log"},
            {"no-grid"});
  if (args.positionals().size() != 1) throw UsageError("expected exactly one MAP.json");
  const std::string map_path = args.positionals()[0];
  const fs::path dir = args.required("out");
  if (args.value("log") && args.flag("no-grid"))
    throw UsageError("--log and --no-grid exclude each other");
  auto formats = parse_formats(args.value("formats").value_or(kDefaultFormats));
  ExportOptions options;
  options.png_px_per_m = resolution(args, "png-px-per-m", options.png_px_per_m);
  options.svg_px_per_m = resolution(args, "svg-px-per-m", options.svg_px_per_m);
  if (auto o = args.value("origin")) options.origin = parse_origin(*o);

  VehicleMap map = load_map_file(map_path);
  // The trajectory is not part of map.json: `parkmap run` writes it next to it.
  const fs::path default_trajectory = fs::path(map_path).parent_path() / "trajectory.csv";
  if (auto t = args.value("trajectory")) {
    map.trajectory = read_trajectory(*t, err);
  } else if (fs::exists(default_trajectory)) {
    map.trajectory = read_trajectory(default_trajectory.string(), err);
  }

  std::vector<Eigen::Vector2d> scan_points;
  if (auto log = args.value("scan-points")) {
    if (map.trajectory.empty()) {
      throw InputError("--scan-points needs the trajectory: no " + default_trajectory.string() +
                       " (give it with --trajectory CSV)");
    }
    auto source = open_log(*log);
    const WorldScanPoints w = world_scan_points(*source, map.trajectory);
    if (w.scans_used == 0) {
      throw InputError(*log + ": no scan lies within the trajectory's time span");
    }
    scan_points = w.points;
    if (w.scans_outside > 0) {
      err << "parkmap export: " << w.scans_outside << " scan(s) of " << *log
          << " lie outside the trajectory's time span and are not drawn\n";
    }
  }

  const fs::path beside = fs::path(map_path).parent_path();
  // Only the pictures and the grid format use it: a bad grid.yaml does not stop a CSV export.
  if (formats.count("svg") || formats.count("png") || formats.count("grid"))
    options.grid = find_grid(args, map, beside, err);
  if (!args.value("formats") && options.grid) formats.insert("grid");
  if (formats.count("grid") && !options.grid) {
    throw InputError("--formats grid: no grid: no " + (beside / "grid.yaml").string() +
                     (args.flag("no-grid") ? " read (--no-grid)" : "") +
                     " (build one from the log with --log LOG)");
  }

  // A PNG too large for the map is a usage problem; find it before writing anything.
  cv::Mat png;
  if (formats.count("png")) {
    try {
      png = render_map_image(map, scan_points, options);
    } catch (const InputError& e) {
      throw UsageError(std::string("--png-px-per-m: ") + e.what());
    }
  }

  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw IoError("cannot create output folder " + dir.string() + ": " +
                  (ec ? ec.message() : "not a folder"));
  }
  // Each writer returns the paths it wrote (csv: trees.csv too on a tree map).
  using Paths = std::vector<std::string>;
  const std::map<std::string, std::function<Paths(const std::string&)>> writers = {
      {"json", [&](const std::string& p) { return save_map_file(p, map), Paths{p}; }},
      {"csv", [&](const std::string& p) { return export_map_csv(p, map); }},
      {"svg",
       [&](const std::string& p) { return export_svg(p, map, scan_points, options), Paths{p}; }},
      {"png", [&](const std::string& p) { return save_png_image(p, png), Paths{p}; }},
      {"geojson",
       [&](const std::string& p) { return export_geojson(p, map, options.origin), Paths{p}; }},
      {"grid", [&](const std::string& p) { return save_grid_files(p, *options.grid); }}};
  int failures = 0;
  for (const auto& [format, name] : kFormats) {
    if (!formats.count(format)) continue;
    const std::string path = (dir / name).string();
    try {
      for (const std::string& p : writers.at(format)(path)) out << "wrote " << p << "\n";
    } catch (const IoError& e) {
      // Keep going: the other formats may still be writable; the exit code reports the failure.
      err << "parkmap export: " << e.what() << "\n";
      ++failures;
    }
  }
  if (failures > 0) {
    err << "parkmap export: " << failures << " of " << formats.size()
        << " files not written (the previous versions, if any, are unchanged)\n";
    return kExitIo;
  }
  out << "exported " << map.vehicles.size() << " vehicles, ";
  if (!map.trees.empty()) out << map.trees.size() << " trees, ";
  out << map.trajectory.size() << " trajectory poses, " << scan_points.size() << " scan points";
  if (options.grid) {
    out << ", a " << options.grid->cols() << " x " << options.grid->rows() << " grid of "
        << options.grid->resolution_m << " m cells";
  }
  out << (options.origin ? " (GeoJSON in WGS84)" : "") << "\n";
  return kExitOk;
}

}  // namespace parkmap::cli
