#include "core/revisit/saved_map_start.h"

#include "core/mapping/map_refinement.h"

namespace parkmap {

SavedMapStart start_in_saved_map(const RefinementSteps& steps, const std::vector<Pose2>& run_poses,
                                 const SavedMapStructure& saved, const Params& params) {
  SavedMapStart out;
  if (steps.empty() || steps.size() != run_poses.size()) return out;
  // The motion factors' path (odometry and scan links) in the run's frame: its relative motions
  // are what tracking and relocalisation trust between fixes.
  const std::vector<Pose2> path =
      motion_only_path(steps, run_poses, params.slam, params.mapping, {}, params.loop);
  if (saved.initial_pose) {
    out.transform = *saved.initial_pose;
  } else {
    out.relocalisation = relocalise(steps, path, saved, params.scanmatch, params.revisit);
    out.relocalised = true;
    if (!out.relocalisation.found) return out;
    out.transform = out.relocalisation.pose * path[0].inverse();
  }
  std::vector<Pose2> placed = path;
  for (Pose2& p : placed) p = *out.transform * p;
  out.localisation =
      localise_steps(steps, placed, saved, params.scanmatch, params.slam, params.revisit);
  return out;
}

}  // namespace parkmap
