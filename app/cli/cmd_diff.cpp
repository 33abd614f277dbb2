// parkmap diff A/map.json B/map.json --out DIR [--json] [tolerances]: what changed between two
// visits (core/revisit/map_diff.h). Each map's coverage is the occupancy grid `parkmap run`
// wrote beside it (grid.yaml + grid.png); without one, the other map's unmatched vehicles are
// unobserved, and the missing grid is said on stderr.
#include <filesystem>
#include <optional>
#include <ostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/io/changes_export.h"
#include "core/io/grid_files.h"
#include "core/io/map_json.h"

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kUsage =
    "Usage: parkmap diff A/map.json B/map.json --out DIR [--json]\n"
    "                    [--unchanged-m M] [--unchanged-deg D] [--same-bay-m M] [--clear-view F]\n"
    "Writes DIR/changes.csv, changes.geojson, changes.svg and prints\n"
    "unchanged=N moved=N left=N arrived=N unobserved=N. A vehicle of A is left only where B's\n"
    "grid (grid.yaml beside B's map.json) saw its place free, else unobserved; arrived likewise\n"
    "with A's grid. --unchanged-m (0.5) / --unchanged-deg (10): same place; --same-bay-m (1.2):\n"
    "a match farther than the unchanged tolerances is moved; --clear-view (0.5): the fraction\n"
    "of a footprint the other grid must show free.\n";

std::optional<GridMap> grid_beside(const std::string& map_path, std::ostream& err,
                                   const std::string& other) {
  const fs::path yaml = fs::path(map_path).parent_path() / "grid.yaml";
  if (!fs::exists(yaml)) {
    err << "parkmap diff: no occupancy grid " << yaml.string() << ": every vehicle of " << other
        << " without a match is unobserved\n";
    return std::nullopt;
  }
  return load_grid_files(yaml.string());
}

}  // namespace

int cmd_diff(const Argv& argv, std::ostream& out, std::ostream& err) {
  Args args(argv, {"out", "unchanged-m", "unchanged-deg", "same-bay-m", "clear-view"}, {"json"});
  if (args.positionals().size() != 2) {
    if (argv.empty()) err << kUsage;
    throw UsageError("expected two maps: A/map.json B/map.json");
  }
  const std::string dir = args.required("out");
  MapDiffOptions o;
  o.unchanged_distance_m = args.number("unchanged-m", o.unchanged_distance_m);
  o.unchanged_angle_rad = deg2rad(args.number("unchanged-deg", rad2deg(o.unchanged_angle_rad)));
  o.same_bay_distance_m = args.number("same-bay-m", o.same_bay_distance_m);
  o.clear_view_fraction = args.number("clear-view", o.clear_view_fraction);
  if (!(o.unchanged_distance_m > 0.0)) throw UsageError("--unchanged-m: expected metres > 0");
  if (!(o.unchanged_angle_rad > 0.0)) throw UsageError("--unchanged-deg: expected degrees > 0");
  if (!(o.same_bay_distance_m >= o.unchanged_distance_m)) {
    throw UsageError("--same-bay-m: expected metres >= --unchanged-m");
  }
  if (!(o.clear_view_fraction > 0.0 && o.clear_view_fraction <= 1.0)) {
    throw UsageError("--clear-view: expected a fraction in (0, 1]");
  }
  const std::string& path_a = args.positionals()[0];
  const std::string& path_b = args.positionals()[1];
  const VehicleMap a = load_map_file(path_a);
  const VehicleMap b = load_map_file(path_b);
  const std::optional<GridMap> grid_a = grid_beside(path_a, err, path_b);
  const std::optional<GridMap> grid_b = grid_beside(path_b, err, path_a);
  const MapDiff diff =
      diff_maps(a, grid_a ? &*grid_a : nullptr, b, grid_b ? &*grid_b : nullptr, o, path_a, path_b);
  fs::create_directories(dir);
  const std::vector<std::string> files = export_changes(dir, diff);
  if (args.flag("json")) {
    nlohmann::ordered_json j = {{"a", path_a}, {"b", path_b}};
    j["counts"] = changes_to_geojson(diff)["counts"];
    j["grid_a"] = diff.grid_a;
    j["grid_b"] = diff.grid_b;
    j["structure_disagreement"] = {{"a_in_b", diff.a_in_b.disagreement()},
                                   {"a_in_b_cells", diff.a_in_b.compared},
                                   {"b_in_a", diff.b_in_a.disagreement()},
                                   {"b_in_a_cells", diff.b_in_a.compared}};
    j["files"] = files;
    out << j.dump(1) << "\n";
  } else {
    out << change_counts(diff) << "\n";
  }
  return kExitOk;
}

}  // namespace parkmap::cli
