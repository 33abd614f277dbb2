#include "core/revisit/map_localisation.h"

#include "core/revisit/online_map_localiser.h"

namespace parkmap {

MapLocalisation localise_steps(const RefinementSteps& steps, const std::vector<Pose2>& path,
                               const SavedMapStructure& saved, const ScanMatchOptions& options,
                               const SlamOptions& slam, const MapLocalisationOptions& revisit) {
  MapLocalisation out;
  if (steps.empty() || steps.size() != path.size()) return out;
  // `path` is already in the saved frame: the tracker starts from path[0] itself.
  OnlineMapLocaliser tracker(Pose2(), options, slam, revisit);
  for (size_t i = 0; i < steps.size(); ++i) {
    MapTrackingStep s = tracker.step(path[i], path[i], steps[i]->scan_points.get(), saved);
    if (s.prior) {
      s.prior->step = static_cast<int>(i);
      out.priors.push_back(*s.prior);
    }
  }
  out.steps = tracker.tracking().steps;
  out.gated = tracker.tracking().gated;
  out.mean_score = tracker.tracking().mean_score;
  return out;
}

}  // namespace parkmap
