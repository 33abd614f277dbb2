#pragma once
// The frames that show the pose graph's map in place of the filter's live merge (issue 18):
// the online solves' (core/pipeline/online_refiner.h) while a log plays or a scanner streams,
// and the final refinement on a log's last scan. Pure C++ over immutable frames.
#include <memory>
#include <string>

#include "app/studio/pipeline_runner.h"
#include "app/studio/studio_frame.h"
#include "core/pipeline/online_refiner.h"

namespace parkmap::studio {

// `frame` (of a scan at or after the solve's last) with the solve's map, loop closures and
// occupancy grid in place of its own.
std::shared_ptr<const Frame> with_online_map(const Frame& frame, const OnlineMap& online);

// The log's last frame with the final map: `runner`'s pipeline refined over the whole run
// (Pipeline::build_map, what File > Export and `parkmap run` write), its loop closures and its
// occupancy grid (from the steps' kept surfaces: the studio's log is in memory, not a source to
// read again as `parkmap run` does), and the trajectory the map was made along.
struct FinalMap {
  std::shared_ptr<const Frame> frame;
  std::shared_ptr<const Trajectory> trajectory;
};
FinalMap with_final_map(const Frame& frame, const PipelineRunner& runner,
                        const std::string& log_name);

// The path `frame`'s map was made along, one robot pose per scan so far: the final map's, or
// the online solve's continued by the live path (online_trajectory); empty when the frame shows
// the filter's own merge.
Trajectory corrected_trajectory(const StudioFrame& frame);

}  // namespace parkmap::studio
