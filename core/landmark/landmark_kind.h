#pragma once
// The kinds of landmark the pipeline maps (issue 10) and the size FastSLAM assumes for them.
// Shared by detection (the extractors), SLAM and the log sources (which may suggest a kind)
// without any of them depending on another.
namespace parkmap {

// Vehicles (section 3's detector) or tree trunks (point landmarks; Victoria Park).
enum class LandmarkKind { kVehicles, kTrees };

// The landmarks' kind and the size used to decide what they hide and whether they are in view.
struct LandmarkShape {
  LandmarkKind kind = LandmarkKind::kVehicles;
  double length_m = 4.5;  // vehicles: the assumed vehicle size; points: the footprint diameter
  double width_m = 1.8;
};

}  // namespace parkmap
