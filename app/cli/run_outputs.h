#pragma once
// What `parkmap run` writes into its output folder at the end of a run (cmd_run.cpp): map.json,
// trajectory.csv, trajectory_best.csv, trajectory_odom.csv (with odometry), closures.csv (when
// refined), grid.png + grid.yaml (grid.enabled), structure.csv and stats.json, each written
// atomically.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include "core/io/diagnostic.h"
#include "core/pipeline/pipeline.h"
#include "core/pipeline/run_stats.h"

namespace parkmap::cli {

// Builds `pipeline`'s final map (Pipeline::build_map) and writes the outputs into `dir`; `name`
// is the source's name (map.json's source), `stats` the per-scan timings, `wall_s` the run's wall
// time, `read` the source's record counts, `log` the log's path to read again for the occupancy
// grid (none: a live session, whose grid comes from the steps' kept surfaces; when there are
// none that is said on `err`). Returns the number of map landmarks (vehicles or trees).
// Throws InputError when a saved map's start (run --map) was not found: nothing is written.
size_t write_run_outputs(const std::filesystem::path& dir, const Pipeline& pipeline,
                         const std::string& name, const RunStats& stats, double wall_s,
                         const ReadStats& read, const std::optional<std::string>& log,
                         std::ostream& err);

}  // namespace parkmap::cli
