#include "app/cli/run_outputs.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "core/grid/grid_builder.h"
#include "core/io/atomic_file.h"
#include "core/io/diagnostic.h"
#include "core/io/grid_files.h"
#include "core/io/log_open.h"
#include "core/io/loop_closures_csv.h"
#include "core/io/map_json.h"
#include "core/io/structure_csv.h"
#include "core/io/trajectory_csv.h"
#include "core/revisit/structure_points.h"

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// grid.png + grid.yaml along the final trajectory from `log` read again (every scan's
// returns), or in a live session from the refinement steps' kept surfaces; the grid's figures
// go to `stats`. A live session whose steps kept none (loop.enabled or
// mapping.refine_scan_links off) gets no grid, said on `err`.
void write_grid(const fs::path& dir, const Pipeline& pipeline, const VehicleMap& map,
                const std::optional<std::string>& log, nlohmann::json& stats, std::ostream& err) {
  const auto t0 = Clock::now();
  const GridOptions& options = pipeline.params().grid;
  std::optional<GridMap> grid;
  int64_t scans = 0;
  if (log) {
    auto source = open_log(*log);
    GridFromLog g = grid_from_log(*source, map.trajectory, map.vehicles, options);
    scans = g.scans_cast;
    grid = std::move(g.grid);
  } else {
    const RefinementSteps& steps = pipeline.refinement_steps();
    grid = grid_from_steps(steps, map.trajectory, map.vehicles, options);
    scans = std::count_if(steps.begin(), steps.end(), [](const auto& s) { return s->scan_points; });
  }
  if (!grid) {
    err << "parkmap run: no occupancy grid: the steps kept no scan points (loop.enabled or "
           "mapping.refine_scan_links is off)\n";
    return;
  }
  save_grid_files((dir / "grid.yaml").string(), *grid);
  stats["grid"] = {{"cols", grid->cols()},
                   {"rows", grid->rows()},
                   {"resolution_m", grid->resolution_m},
                   {"occupied_cells", grid->count(GridMap::kOccupied)},
                   {"free_cells", grid->count(GridMap::kFree)},
                   {"from", log ? "log" : "steps"},
                   {"scans_cast", scans},
                   {"ms", std::chrono::duration<double, std::milli>(Clock::now() - t0).count()}};
}

}  // namespace

size_t write_run_outputs(const fs::path& dir, const Pipeline& pipeline, const std::string& name,
                         const RunStats& stats, double wall_s, const ReadStats& read,
                         const std::optional<std::string>& log, std::ostream& err) {
  MapRefinement refinement;
  const VehicleMap map = pipeline.build_map(name, &refinement);
  if (refinement.saved_map && !refinement.saved_map->transform) {
    const Relocalisation& r = refinement.saved_map->relocalisation;
    char scores[160];
    std::snprintf(scores, sizeof scores, " (best match score %.2f; another place %.2f)", r.score,
                  r.alternative_score);
    throw InputError("--map: the start was not found in the saved map: " + r.refused + scores +
                     "; nothing written. Give it with --initial-pose X,Y,THETA");
  }
  save_map_file((dir / "map.json").string(), map);
  save_trajectory_csv((dir / "trajectory.csv").string(), map.trajectory);
  if (refinement.steps > 0)
    save_loop_closures_csv((dir / "closures.csv").string(), refinement.closures, map.trajectory);
  save_trajectory_csv((dir / "trajectory_best.csv").string(),
                      pipeline.best_trajectory().to_trajectory());
  if (!pipeline.odometry_trajectory().empty()) {
    save_trajectory_csv((dir / "trajectory_odom.csv").string(),
                        pipeline.odometry_trajectory().to_trajectory());
  }
  nlohmann::json j = stats.to_json(wall_s, static_cast<int64_t>(map.vehicles.size()));
  if (!map.trees.empty()) j["map_trees"] = map.trees.size();
  j["source"] = {{"log", name}, {"records", read.records}, {"skipped", read.skipped}};
  j["seed"] = pipeline.params().slam.seed;
  if (refinement.steps > 0) {
    j["refinement"] = {
        {"steps", refinement.steps},
        {"observations", refinement.observations},
        {"associated", refinement.associated},
        {"iterations", refinement.iterations},
        {"cost_before", refinement.cost_before},
        {"cost_after", refinement.cost_after},
        {"started_from_odometry", refinement.started_from_odometry},
        {"scan_links", refinement.scan_links},
        {"cost_from_filter", refinement.cost_from_filter},
        {"cost_from_odometry", refinement.cost_from_odometry},
        {"odometry_scale_error", refinement.odometry_scale_error},
        {"odometry_rotation_scale_error", refinement.odometry_rotation_scale_error},
        {"odometry_heading_drift_rad_per_m", refinement.odometry_heading_drift_rad_per_m},
        {"link_noise_scale", refinement.link_noise_scale},
        {"ms", refinement.elapsed_ms},
        {"audit", {{"vehicles", refinement.audited}, {"dropped", refinement.audit_dropped}}},
        {"duplicates_merged", refinement.duplicates_merged},
        {"rebuild",
         {{"dropped", refinement.rebuild_dropped},
          {"added", refinement.rebuild_added},
          {"unassociated", refinement.rebuild_unassociated}}}};
    if (const auto& saved = refinement.saved_map; saved && saved->transform) {
      const Pose2& t = *saved->transform;
      const MapLocalisation& l = saved->localisation;
      j["saved_map"] = {{"steps", l.steps},
                        {"localised", l.priors.size()},
                        {"gated", l.gated},
                        {"mean_score", l.mean_score},
                        {"transform", {t.x, t.y, t.theta}},
                        {"relocalised", saved->relocalised}};
      if (saved->relocalised) {
        j["saved_map"]["relocalise_score"] = saved->relocalisation.score;
        j["saved_map"]["alternative_score"] = saved->relocalisation.alternative_score;
      }
    }
    const LoopClosureSearch& l = refinement.loops;
    nlohmann::json rejected = nlohmann::json::object();
    for (const char* reason : LoopClosureSearch::kReasons) rejected[reason] = l.refused_for(reason);
    const auto long_links = std::count_if(refinement.closures.begin(), refinement.closures.end(),
                                          [](const LoopClosure& c) { return c.long_link; });
    j["loop_closure"] = {{"candidates", l.candidates},
                         {"accepted", refinement.closures.size()},
                         {"long_links", long_links},
                         {"rejected", rejected},
                         {"search_ms", l.ms}};
  }
  if (pipeline.params().grid.enabled) write_grid(dir, pipeline, map, log, j, err);
  // What a later visit localises against (run --map): the steps' returns along the final path.
  const std::vector<Eigen::Vector2d> structure =
      structure_points(pipeline.refinement_steps(), map.trajectory);
  if (!structure.empty()) {
    save_structure_csv((dir / "structure.csv").string(), structure);
    j["structure_points"] = structure.size();
  }
  write_file_atomically((dir / "stats.json").string(),
                        [&](std::ostream& out) { out << j.dump(2) << "\n"; });
  return map.vehicles.size() + map.trees.size();
}

}  // namespace parkmap::cli
