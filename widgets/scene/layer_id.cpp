#include "widgets/scene/layer_id.h"

#include "widgets/palette.h"

namespace parkmap {

const std::array<LayerInfo, kLayerCount>& layer_infos() {
  static const std::array<LayerInfo, kLayerCount> kInfos = {{
      {LayerId::kGrid, "grid", "Occupancy grid (structure)", -0.005},
      {LayerId::kHistory, "history", "Past scans", 0.00},
      {LayerId::kBays, "bays", "Bays: free, occupied (reference map)", 0.005},
      {LayerId::kMap, "map", "Merged map (vehicles, trees)", 0.01},
      {LayerId::kChanges, "changes", "Changes since the reference map", 0.015},
      {LayerId::kScan, "scan", "Scan points (by cluster)", 0.02},
      {LayerId::kScanMatch, "scan-match", "Scan match", 0.025},
      {LayerId::kSegments, "segments", "Segments", 0.03},
      {LayerId::kHypotheses, "hypotheses", "Stage-1 hypotheses", 0.04, false},
      {LayerId::kRejected, "rejected", "Rejected (gating boxes)", 0.05, false},
      {LayerId::kAccepted, "accepted", "Accepted (gating boxes)", 0.06},
      {LayerId::kTruth, "truth", "Truth: matched, false, missed", 0.062},
      {LayerId::kTrunks, "trunks", "Tree trunks (this scan)", 0.065},
      {LayerId::kLandmarks, "landmarks", "Landmarks (2 sigma)", 0.07},
      {LayerId::kMeanTrajectory, "trajectory", "Mean trajectory", 0.08},
      {LayerId::kBestTrajectory, "best-trajectory", "Best-particle trajectory", 0.09},
      {LayerId::kGraphTrajectory, "graph-trajectory", "Corrected trajectory (pose graph)", 0.0905},
      {LayerId::kTruthPath, "truth-path", "Trajectory error vs truth (0-1 m)", 0.091},
      {LayerId::kLoopClosures, "loop-closures", "Loop closures", 0.092},
      {LayerId::kGps, "gps", "GPS fixes (aligned)", 0.095},
      {LayerId::kParticles, "particles", "Particles", 0.10},
      {LayerId::kRobot, "robot", "Robot", 0.11},
  }};
  return kInfos;
}

const LayerInfo& layer_info(LayerId id) {
  for (const auto& info : layer_infos()) {
    if (info.id == id) return info;
  }
  return layer_infos().front();
}

std::vector<LayerId> default_layers() {
  std::vector<LayerId> out;
  for (const auto& info : layer_infos()) {
    if (info.on_by_default) out.push_back(info.id);
  }
  return out;
}

std::optional<LayerId> layer_from_name(std::string_view name) {
  for (const auto& info : layer_infos()) {
    if (info.name == name) return info.id;
  }
  return std::nullopt;
}

QColor layer_color(LayerId id) {
  switch (id) {
    case LayerId::kHistory:
      return palette::history_points();
    case LayerId::kScan:
      return palette::scan_points();
    case LayerId::kSegments:
      return palette::segments();
    case LayerId::kHypotheses:
      return palette::hypothesis_stage1();
    case LayerId::kAccepted:
      return palette::accepted_box();
    case LayerId::kRejected:
      return palette::rejected_box();
    case LayerId::kParticles:
      return palette::particles();
    case LayerId::kMeanTrajectory:
      return palette::mean_trajectory();
    case LayerId::kBestTrajectory:
      return palette::best_trajectory();
    case LayerId::kGraphTrajectory:
      return palette::graph_trajectory();
    case LayerId::kLandmarks:
      return palette::landmarks();
    case LayerId::kMap:
      return palette::map_vehicle();
    case LayerId::kRobot:
      return palette::robot();
    case LayerId::kTrunks:
      return palette::trunk();
    case LayerId::kGps:
      return palette::gps();
    case LayerId::kScanMatch:
      return palette::matched_scan();
    case LayerId::kLoopClosures:
      return palette::loop_accepted();
    case LayerId::kGrid:
      return palette::grid_occupied();
    case LayerId::kTruth:
      return palette::truth_matched();
    case LayerId::kTruthPath:
      return palette::heat(0.7);
    case LayerId::kChanges:
      return palette::change_left();
    case LayerId::kBays:
      return palette::bay_free();
  }
  return palette::scan_points();
}

}  // namespace parkmap
