// parkmap inspect OUTDIR --log LOG --contact-sheet SHEET.png [--tile-px N] [--columns N]
//   [--radius-m R] [--scale-bar | --no-scale-bar]
// A review picture of a `parkmap run` output folder: the scans of LOG placed along
// OUTDIR/trajectory.csv (matched by time, core/io/scan_points_export.h) and drawn around each
// vehicle of OUTDIR/map.json in its own frame, one tile per vehicle (core/io/contact_sheet.h).
// The vehicle's optional "class" field of map.json is shown when present. Every scan of LOG must
// lie within the trajectory's time span (else bad input, exit 2, naming the first scan outside).
// A progress bar goes to stderr while reading LOG when it is a terminal.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <ostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/progress_bar.h"
#include "core/io/contact_sheet.h"
#include "core/io/diagnostic.h"
#include "core/io/log_open.h"
#include "core/io/map_json.h"
#include "core/io/png_export.h"
#include "core/io/scan_points_export.h"
#include "core/io/trajectory_csv.h"

namespace parkmap::cli {

namespace {

namespace fs = std::filesystem;

constexpr const char* kOutdirHint = "expected a `parkmap run` output folder";

// The "class" of each vehicle of map.json, in the order of its "vehicles" array (the order
// load_map_file keeps); "" where absent. `path` has already been read by load_map_file.
std::vector<std::string> vehicle_classes(const fs::path& path) {
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  std::vector<std::string> classes;
  if (!j.is_object() || !j.contains("vehicles") || !j["vehicles"].is_array()) return classes;
  for (const auto& v : j["vehicles"]) {
    const bool named = v.is_object() && v.contains("class") && v["class"].is_string();
    classes.push_back(named ? v["class"].get<std::string>() : std::string());
  }
  return classes;
}

fs::path required_file(const fs::path& dir, const char* name, const char* what) {
  const fs::path p = dir / name;
  if (!fs::is_regular_file(p)) {
    throw IoError(p.string() + ": no such file (" + kOutdirHint + " with " + what + ")");
  }
  return p;
}

Trajectory read_trajectory(const fs::path& path, std::ostream& err) {
  ReadStats stats;
  Trajectory t = load_trajectory_csv(path.string(), &stats);
  if (stats.skipped > 0) {
    err << "parkmap inspect: skipped " << stats.skipped
        << " malformed trajectory line(s), first: " << stats.diagnostics.front().to_string()
        << "\n";
  }
  if (t.empty()) {
    throw InputError(path.string() +
                     ": no poses (expected one row t_s,x_m,y_m,theta_rad per scan)");
  }
  return t;
}

ContactSheetOptions sheet_options(const Args& args) {
  ContactSheetOptions o;
  const long tile = args.integer("tile-px", o.tile_px);
  if (tile < 64 || tile > 4096) throw UsageError("--tile-px: expected 64..4096");
  o.tile_px = static_cast<int>(tile);
  const long columns = args.integer("columns", 0);
  if (columns < 0 || columns > 1000) throw UsageError("--columns: expected 1..1000 (0: auto)");
  o.columns = static_cast<int>(columns);
  o.radius_m = args.number("radius-m", o.radius_m);
  if (!(o.radius_m > 0.0 && o.radius_m <= 1000.0)) {
    throw UsageError("--radius-m: expected (0, 1000] metres");
  }
  if (args.flag("scale-bar") && args.flag("no-scale-bar")) {
    throw UsageError("--scale-bar and --no-scale-bar exclude each other");
  }
  o.scale_bar = !args.flag("no-scale-bar");
  return o;
}

// The scan points of `log` along `trajectory`; every scan must have a pose.
WorldScanPoints scan_points(const std::string& log, const Trajectory& trajectory,
                            const fs::path& trajectory_path, int64_t expected_scans,
                            std::ostream& err) {
  auto source = open_log(log);
  // A bar only for a person watching: stderr is the process's terminal. The map's scan count
  // is the expected total.
  const bool tty = &err == &std::cerr && isatty(STDERR_FILENO);
  ProgressBar bar(tty ? &err : nullptr, expected_scans);
  int64_t read = 0;
  WorldScanPoints w = world_scan_points(*source, trajectory, 0.05, [&](int64_t k) {
    read = k;
    bar.update(k);
  });
  bar.update(read, true);
  if (w.scans_outside > 0) {
    char span[160];
    std::snprintf(span, sizeof span, "[%.3f, %.3f] s", trajectory.front().t_s,
                  trajectory.back().t_s);
    char first[96];
    std::snprintf(first, sizeof first, "scan %lld (t = %.3f s)",
                  static_cast<long long>(w.first_outside_index), w.first_outside_t_s);
    throw InputError(log + ": " + std::to_string(w.scans_outside) + " of " + std::to_string(read) +
                     " scans lie outside the time span " + span + " of " +
                     trajectory_path.string() + ", the first is " + first +
                     ": expected a trajectory covering every scan of the log (is OUTDIR a run "
                     "of this log, without --max-scans or --duration?)");
  }
  if (w.scans_used == 0) throw InputError(log + ": no scans (expected a log with laser scans)");
  if (source->stats().skipped > 0) {
    err << "parkmap inspect: skipped " << source->stats().skipped
        << " malformed record(s), first: " << source->stats().diagnostics.front().to_string()
        << "\n";
  }
  return w;
}

}  // namespace

int cmd_inspect(const Argv& argv, std::ostream& out, std::ostream& err) {
  const Args args(argv, {"log", "contact-sheet", "tile-px", "columns", "radius-m"},
                  {"scale-bar", "no-scale-bar"});
  if (args.positionals().size() != 1) throw UsageError("expected exactly one OUTDIR");
  const fs::path dir = args.positionals()[0];
  const std::string log = args.required("log");
  const fs::path sheet_path = args.required("contact-sheet");
  ContactSheetOptions options = sheet_options(args);

  if (!fs::is_directory(dir)) {
    throw IoError(dir.string() + ": no such folder (" + kOutdirHint +
                  " with map.json and trajectory.csv)");
  }
  const fs::path map_path = required_file(dir, "map.json", "map.json");
  const fs::path trajectory_path = required_file(dir, "trajectory.csv", "trajectory.csv");
  const VehicleMap map = load_map_file(map_path.string());
  const std::vector<std::string> classes = vehicle_classes(map_path);
  const Trajectory trajectory = read_trajectory(trajectory_path, err);

  const WorldScanPoints w = scan_points(log, trajectory, trajectory_path, map.source_scans, err);
  const std::string log_name = fs::path(log).filename().string();
  if (!map.source_log.empty() && map.source_log != log_name) {
    err << "parkmap inspect: warning: " << map_path.string() << " was made from " << map.source_log
        << ", not " << log_name << "\n";
  }
  options.log_name = log_name;
  const cv::Mat sheet = render_contact_sheet(map, w.points, classes, options);

  if (sheet_path.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(sheet_path.parent_path(), ec);
    if (ec || !fs::is_directory(sheet_path.parent_path())) {
      throw IoError("cannot create folder " + sheet_path.parent_path().string() + " for " +
                    sheet_path.string() + (ec ? ": " + ec.message() : ": not a folder"));
    }
  }
  save_png_image(sheet_path.string(), sheet);
  const cv::Size grid = contact_sheet_grid(map.vehicles.size(), options);
  out << "wrote " << sheet_path.string() << " (" << sheet.cols << " x " << sheet.rows << " px, "
      << map.vehicles.size() << " vehicles in " << grid.width << " x " << grid.height << " tiles, "
      << w.points.size() << " scan points from " << w.scans_used << " scans)\n";
  return kExitOk;
}

}  // namespace parkmap::cli
