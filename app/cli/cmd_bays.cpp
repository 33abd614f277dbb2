// parkmap bays MAP.json [MAP2.json ...] --out DIR: rows and bays inferred from aligned vehicles
// (core/revisit/bays.h), their state for the last map given. Each map's grid is the grid.yaml
// beside it (`parkmap run` writes it); the last map's decides which bays it saw free.
#include <filesystem>
#include <iomanip>
#include <optional>
#include <ostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/io/bays_export.h"
#include "core/io/grid_files.h"
#include "core/io/map_json.h"

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kUsage =
    "Usage: parkmap bays MAP.json [MAP2.json ...] --out DIR [--json]\n"
    "Infers parking rows and bays from the maps' aligned vehicles (one frame; several maps: the\n"
    "union of the bays ever used) and writes DIR/bays.csv and bays.geojson; occupancy is the\n"
    "last map's, free only where its grid (grid.yaml beside it) saw the bay free. Prints the\n"
    "occupied, free and unknown bays per row; lone: vehicles with no aligned neighbour (no bay).\n";

}  // namespace

int cmd_bays(const Argv& argv, std::ostream& out, std::ostream& err) {
  Args args(argv, {"out"}, {"json"});
  if (args.positionals().empty()) {
    if (argv.empty()) err << kUsage;
    throw UsageError("expected at least one map: MAP.json [MAP2.json ...]");
  }
  const std::string dir = args.required("out");
  std::vector<VehicleMap> maps;
  std::vector<std::optional<GridMap>> grids;
  for (const auto& path : args.positionals()) {
    maps.push_back(load_map_file(path));
    const fs::path yaml = fs::path(path).parent_path() / "grid.yaml";
    grids.push_back(fs::exists(yaml) ? std::optional<GridMap>(load_grid_files(yaml.string()))
                                     : std::nullopt);
  }
  const std::string& last = args.positionals().back();
  if (!grids.back()) {
    err << "parkmap bays: no occupancy grid beside " << last
        << ": a bay it has no vehicle in is free only between two of its vehicles\n";
  }
  std::vector<const GridMap*> grid_ptrs;
  for (const auto& g : grids) grid_ptrs.push_back(g ? &*g : nullptr);
  const BayLayout bays = infer_bays(maps, grid_ptrs, BayOptions{}, args.positionals());
  fs::create_directories(dir);
  const std::vector<std::string> files = export_bays(dir, bays);
  int occupied = 0, free = 0, unknown = 0;
  for (const auto& r : bays.rows) {
    occupied += r.occupied;
    free += r.free;
    unknown += r.unknown;
  }
  if (args.flag("json")) {
    nlohmann::ordered_json j = {{"maps", args.positionals()}};
    j["rows"] = bays_to_geojson(bays)["rows"];
    j["totals"] = {{"bays", bays.bays.size()}, {"occupied", occupied},  {"free", free},
                   {"unknown", unknown},       {"unseen", bays.unseen}, {"lone", bays.lone}};
    j["files"] = files;
    out << j.dump(1) << "\n";
    return kExitOk;
  }
  for (size_t r = 0; r < bays.rows.size(); ++r) {
    const BayRow& row = bays.rows[r];
    out << "row " << r << ": occupied=" << row.occupied << " free=" << row.free
        << " unknown=" << row.unknown << " pitch_m=" << std::fixed << std::setprecision(2)
        << row.pitch_m << "\n";
  }
  out << "bays=" << bays.bays.size() << " occupied=" << occupied << " free=" << free
      << " unknown=" << unknown << " rows=" << bays.rows.size() << " lone=" << bays.lone << "\n";
  return kExitOk;
}

}  // namespace parkmap::cli
