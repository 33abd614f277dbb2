#pragma once
// The map scored against truth for a tune of the filter and the map (issue 21, `--tune slam`):
// one pipeline run per log (section 2's FastSLAM, section 4's merge and the refinement), its map
// and trajectory evaluated as `parkmap eval` does (core/mapping/map_eval.h).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/detection/detection.h"
#include "core/io/scan_record.h"
#include "core/io/scan_source.h"
#include "core/mapping/map_eval.h"
#include "core/pipeline/params.h"
#include "core/sim/truth.h"

namespace parkmap {

struct MappingCase {
  std::string name;
  std::vector<ScanRecord> records;
  Truth truth;
  std::vector<bool> considered;  // truth vehicles that count for recall (seen in 2 scans)
  // Detections made once with `detection_params` when only SLAM options are tuned (the
  // detector's options then do not change between trials); empty: detect in each trial.
  std::vector<std::shared_ptr<const Detection>> detections;
};

// Reads the whole source. Throws InputError naming the log when it has no scan or the truth has
// no trajectory.
MappingCase make_mapping_case(ScanSource& source, Truth truth, const MapEvalOptions& eval = {});

// Fills c.detections with the detections of `params` (the detector is deterministic).
void precompute_detections(MappingCase& c, const Params& params);

struct MappingScore {
  MapEval map;
  TrajectoryEval trajectory;
};

// Runs the pipeline with `params` on each case (cases shared out to `jobs` threads) and
// evaluates it. When `stop` returns true (polled between scans), runs end early; the caller
// discards the result. Detections in a case are used only when they exist (precompute_detections
// with the same detector options).
std::vector<MappingScore> score_mapping(const std::vector<MappingCase>& cases, const Params& params,
                                        int jobs, const std::function<bool()>& stop = {},
                                        const MapEvalOptions& eval = {});

// The pooled map precision and recall of several scores (matched pairs over all logs).
double pooled_precision(const std::vector<MappingScore>& scores);
double pooled_recall(const std::vector<MappingScore>& scores);

}  // namespace parkmap
