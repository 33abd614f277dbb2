#include "app/studio/log_applicability.h"

#include <QObject>

#include "widgets/param_model.h"

namespace parkmap::studio {

namespace {

bool vehicle_detection_layer(LayerId id) {
  return id == LayerId::kSegments || id == LayerId::kHypotheses || id == LayerId::kAccepted ||
         id == LayerId::kRejected || id == LayerId::kTruth;
}

// Groups read only by the vehicle detector and the vehicle map (core/pipeline/pipeline.cpp
// builds them into the VehicleDetector; with trees the TreeExtractor replaces it).
bool vehicle_only_group(const std::string& group) {
  return group == "vehicle" || group == "segmentation" || group == "histogram" ||
         group == "gating" || group == "structure";
}

}  // namespace

LandmarkKind resolved_landmarks(const Params& params, LandmarkKind suggested) {
  if (params.pipeline.landmarks < 0) return suggested;
  return params.pipeline.landmarks == 1 ? LandmarkKind::kTrees : LandmarkKind::kVehicles;
}

QString layer_inapplicable_reason(LayerId id, const LogTraits& traits) {
  const bool trees = traits.landmarks == LandmarkKind::kTrees;
  if (id == LayerId::kGps && !traits.has_gps) return QObject::tr("This log has no GPS fixes.");
  if ((id == LayerId::kTruth || id == LayerId::kTruthPath) && !traits.has_truth)
    return QObject::tr("No ground truth: File > Open truth, or NAME.truth.json beside NAME.log.");
  if ((id == LayerId::kChanges || id == LayerId::kBays) && !traits.has_reference)
    return QObject::tr("No reference map: File > Open reference map (an earlier run's map.json).");
  if (id == LayerId::kTrunks && !trees)
    return QObject::tr("This log maps vehicles, not tree trunks (pipeline.landmarks).");
  if (vehicle_detection_layer(id) && trees)
    return QObject::tr(
        "This log maps tree trunks: there is no vehicle detection "
        "(pipeline.landmarks).");
  return {};
}

std::map<std::string, QString> inapplicable_params(LandmarkKind landmarks) {
  std::map<std::string, QString> out;
  const ParamModel model;
  if (landmarks == LandmarkKind::kVehicles) {
    const QString why =
        QObject::tr("Tree-trunk landmarks only: this log maps vehicles (pipeline.landmarks).");
    for (const ParamField& f : model.fields()) {
      if (f.group == "tree") out[f.dotted()] = why;
    }
    return out;
  }
  const QString detector =
      QObject::tr("Vehicle detection only: this log maps tree trunks (pipeline.landmarks).");
  for (const ParamField& f : model.fields()) {
    if (vehicle_only_group(f.group)) out[f.dotted()] = detector;
  }
  // Trunk observations have their own noise (tree.sigma_*): the vehicle observation model of
  // core/pipeline/vehicle_slam_observation.cpp is not used.
  const QString noise = QObject::tr(
      "Vehicle observations only: trunks use tree.sigma_range_m, "
      "tree.sigma_range_per_m and tree.sigma_bearing_rad.");
  for (const char* name : {"obs_sigma_xy_m", "obs_sigma_along_m", "obs_sigma_along_measured_m",
                           "obs_sigma_along_unseen_m", "use_landmark_size", "obs_sigma_xy_per_m",
                           "obs_sigma_theta_rad", "obs_sigma_theta_end_only_rad"})
    out[std::string("slam.") + name] = noise;
  // Replaced by the tree group's own values (slam_options() in core/pipeline/pipeline.cpp).
  for (const char* name :
       {"association_radius_m", "new_landmark_gate", "missed_detection_log_odds"})
    out[std::string("slam.") + name] =
        QObject::tr("Replaced by tree.%1 on a tree log.").arg(QString::fromUtf8(name));
  // The rescue of rejected hypotheses (section 4.1) needs the vehicle detector's rejections.
  const QString rescue = QObject::tr("Rescue of rejected vehicle hypotheses: vehicles only.");
  out["mapping.similarity_threshold"] = rescue;
  out["mapping.rescue_noise_scale"] = rescue;
  return out;
}

}  // namespace parkmap::studio
