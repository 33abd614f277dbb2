#pragma once
// The scene's layers: one id per toggleable thing drawn in the scene view, with the name used
// on the command line (--layers), the legend label, the legend colour and the draw height.
#include <QColor>
#include <array>
#include <optional>
#include <string_view>
#include <vector>

namespace parkmap {

enum class LayerId {
  kHistory,          // accumulated points of past scans (with decay)
  kScan,             // current scan points coloured by cluster
  kSegments,         // split-and-merge segments
  kHypotheses,       // stage-1 hypotheses (histogram peaks)
  kAccepted,         // inner/outer gating boxes of accepted hypotheses
  kRejected,         // inner/outer gating boxes of rejected hypotheses
  kParticles,        // particle poses, opacity by weight
  kMeanTrajectory,   // weighted-mean trajectory
  kBestTrajectory,   // best particle's trajectory
  kLandmarks,        // best particle's landmarks with 2-sigma ellipses
  kMap,              // merged map: vehicle rectangles with ids
  kRobot,            // the robot (sensor pose)
  kTrunks,           // tree trunks extracted from the current scan (point landmarks, issue 10)
  kGps,              // GPS fixes aligned to the trajectory (Victoria Park)
  kScanMatch,        // the last update step's scan link: submap (faint) and matched scan
  kLoopClosures,     // the refinement's loop closures (accepted, refused) and submap origins
  kGrid,             // the final map's occupancy grid: the static structure's occupied cells
  kTruth,            // detection against a ground truth: matched, false, missed (dashed) boxes
  kTruthPath,        // the mean trajectory coloured by its distance to the truth trajectory
  kChanges,          // against a reference map: left, arrived, moved, unobserved, unchanged
  kBays,             // against a reference map: the bays of both visits, free or occupied now
  kGraphTrajectory,  // the pose graph's corrected trajectory (online solves, the final map)
};

inline constexpr int kLayerCount = 22;

struct LayerInfo {
  LayerId id;
  std::string_view name;   // command-line name
  std::string_view label;  // legend / menu label
  double z_m;              // draw height: later layers over earlier ones in the top-down view
  // Shown when the studio starts: the layers that read at a glance. The others (stage-1
  // hypotheses and rejected boxes, which outnumber the accepted ones several times and hide
  // them) are one click away in the legend.
  bool on_by_default = true;
};

// In draw order.
const std::array<LayerInfo, kLayerCount>& layer_infos();
const LayerInfo& layer_info(LayerId id);
// The layers with on_by_default, in draw order.
std::vector<LayerId> default_layers();
std::optional<LayerId> layer_from_name(std::string_view name);
// The legend colour of a layer (from widgets/palette.h).
QColor layer_color(LayerId id);

}  // namespace parkmap
