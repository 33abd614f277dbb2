#include "app/studio/refined_frame.h"

#include "core/grid/grid_builder.h"
#include "core/mapping/map_refinement.h"

namespace parkmap::studio {

std::shared_ptr<const Frame> with_online_map(const Frame& frame, const OnlineMap& online) {
  auto out = std::make_shared<Frame>(frame);
  out->map = online.map;
  out->map_index = online.scans - 1;
  out->loop_closures = online.loop_closures;
  out->grid = online.grid;
  return out;
}

FinalMap with_final_map(const Frame& frame, const PipelineRunner& runner,
                        const std::string& log_name) {
  auto last = std::make_shared<Frame>(frame);
  MapRefinement refinement;
  VehicleMap map = runner.build_map(log_name, &refinement);
  const GridOptions& grid = runner.pipeline().params().grid;
  if (grid.enabled) {
    if (auto g = grid_from_steps(runner.pipeline().refinement_steps(), map.trajectory, map.vehicles,
                                 grid))
      last->grid = std::make_shared<const GridMap>(std::move(*g));
  }
  // A Frame's map carries no trajectory (frame.h): the studio frame does (map_trajectory).
  auto trajectory = std::make_shared<const Trajectory>(std::move(map.trajectory));
  map.trajectory.clear();
  last->map = std::make_shared<const VehicleMap>(std::move(map));
  if (!refinement.step_poses.empty()) last->loop_closures = make_loop_closure_view(refinement);
  last->map_index = frame.index;
  return {std::move(last), std::move(trajectory)};
}

Trajectory corrected_trajectory(const StudioFrame& frame) {
  if (frame.map_trajectory) return *frame.map_trajectory;
  if (frame.online && frame.pipeline)
    return online_trajectory(*frame.online, frame.pipeline->mean_trajectory);
  return {};
}

}  // namespace parkmap::studio
