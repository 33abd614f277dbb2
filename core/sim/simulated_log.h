#pragma once
// Writes a simulated run to disk as the rest of parkmap reads it: a CARMEN log (ODOM with the
// noisy odometry + ROBOTLASER1; gzip-compressed when the name ends in ".gz") and truth.json,
// both atomically (temporary file + rename), streaming so that any length fits in memory.
#include <cstdint>
#include <string>

#include "core/sim/layout.h"
#include "core/sim/revisit.h"
#include "core/sim/sim_options.h"

namespace parkmap {

struct SimulatedLogSummary {
  int64_t scans = 0;
  int beams = 0;
  double duration_s = 0.0;  // last minus first timestamp
  size_t vehicles = 0;
  double path_length_m = 0.0;           // true distance driven
  double odometry_final_error_m = 0.0;  // |odometry - truth| at the last scan
};

// Throws InputError for unusable options/layouts, IoError when a file cannot be written (then
// neither file is left half-written). `origin` is written in the log's header comment.
// With `revisit`, its scene is simulated (the seed drives the scanner and odometry) and its
// record goes into the truth (truth.h "revisit").
SimulatedLogSummary write_simulated_log(const Layout& layout, const SimOptions& options,
                                        uint64_t seed, const std::string& log_path,
                                        const std::string& truth_path,
                                        const std::string& origin = "",
                                        const RevisitScene* revisit = nullptr);

}  // namespace parkmap
