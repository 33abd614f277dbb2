#pragma once
// Which scene layers and parameters apply to the open log: a vehicle log has no tree trunks and
// (without GPS fixes) no GPS layer; a tree log (Victoria Park) has no vehicle detection. The
// studio hides what does not apply instead of drawing empty layers and offering sliders that
// have no effect. Pure functions, thread-safe.
#include <QString>
#include <map>
#include <string>

#include "core/landmark/landmark_kind.h"
#include "core/pipeline/params.h"
#include "widgets/scene/layer_id.h"

namespace parkmap::studio {

struct LogTraits {
  LandmarkKind landmarks = LandmarkKind::kVehicles;  // what the pipeline maps on this log
  bool has_gps = false;                              // the log carries GPS fixes
  bool has_truth = false;                            // a ground truth is loaded
  bool has_reference = false;  // a reference map is open (File > Open reference map)
  bool operator==(const LogTraits&) const = default;
};

// pipeline.landmarks resolved for a log that suggests `suggested` (-1 = the log's suggestion).
LandmarkKind resolved_landmarks(const Params& params, LandmarkKind suggested);

// Empty when layer `id` applies to a log with `traits`, else why not (one short sentence).
QString layer_inapplicable_reason(LayerId id, const LogTraits& traits);

// The parameters (dotted names, as in `parkmap params --table`) that have no effect when the
// pipeline maps `landmarks`, each with why (for the disabled slider's tooltip). Every other
// parameter applies.
std::map<std::string, QString> inapplicable_params(LandmarkKind landmarks);

}  // namespace parkmap::studio
