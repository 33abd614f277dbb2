#include "app/studio/refined_frame.h"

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
  const OnlineMap final_map = solve_map(runner.pipeline(), log_name);
  // A Frame's map carries no trajectory (frame.h): the studio frame does (map_trajectory).
  return {with_online_map(frame, final_map), final_map.trajectory};
}

Trajectory corrected_trajectory(const StudioFrame& frame) {
  if (frame.map_trajectory) return *frame.map_trajectory;
  if (frame.online && frame.pipeline)
    return online_trajectory(*frame.online, frame.pipeline->mean_trajectory);
  return {};
}

}  // namespace parkmap::studio
