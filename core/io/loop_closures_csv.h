#pragma once
// closures.csv, written by `parkmap run` beside trajectory.csv (issue 18): the loop closures the
// final pose graph used, one per line, header
// `from_scan,to_scan,from_t_s,to_t_s,x_m,y_m,theta_rad,score,ambiguity`: the two scans' indices
// in the log and times, the pose of the later robot pose in the earlier one's frame (metres,
// radians), the match score in [0, 1] and the second-best / best score ratio (0 when no
// alternative reaches loop.max_ambiguity of the best: the search does not look below it).
#include <iosfwd>
#include <string>
#include <vector>

#include "core/geometry/timed_pose.h"
#include "core/graph/loop_closure.h"

namespace parkmap {

inline constexpr const char* kLoopClosuresCsvHeader =
    "from_scan,to_scan,from_t_s,to_t_s,x_m,y_m,theta_rad,score,ambiguity";

// `trajectory`: one pose per scan (the times); a scan beyond it gets time 0.
void write_loop_closures_csv(std::ostream& out, const std::vector<LoopClosure>& closures,
                             const Trajectory& trajectory);
// Atomic write; throws IoError naming the path.
void save_loop_closures_csv(const std::string& path, const std::vector<LoopClosure>& closures,
                            const Trajectory& trajectory);

}  // namespace parkmap
