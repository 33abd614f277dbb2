#pragma once
// trajectory.csv (DESIGN.md): header `t_s,x_m,y_m,theta_rad`, one pose per line in time
// order, world frame (origin = pose of the first scan). Numbers in the shortest form that
// reads back to the same double.
#include <iosfwd>
#include <string>

#include "core/geometry/timed_pose.h"
#include "core/io/diagnostic.h"

namespace parkmap {

inline constexpr const char* kTrajectoryCsvHeader = "t_s,x_m,y_m,theta_rad";

void write_trajectory_csv(std::ostream& out, const Trajectory& trajectory);
// Atomic write; throws IoError naming the path.
void save_trajectory_csv(const std::string& path, const Trajectory& trajectory);

// Throws IoError when unreadable, InputError (file:1) on a wrong header. Malformed or
// out-of-order lines are skipped and counted in `stats` (file:line and what was expected).
Trajectory load_trajectory_csv(const std::string& path, ReadStats* stats = nullptr);

}  // namespace parkmap
