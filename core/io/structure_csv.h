#pragma once
// structure.csv (issue 20): what a run saw of the car park's surfaces, for a later visit to
// localise against (`parkmap run ... --map PREV/map.json`). Header `x_m,y_m`, one point per
// line in the map's world frame: the returns of every update step placed by the refined path,
// one per structure cell (core/revisit/structure_points.h). Walls, pillars, kerbs and the cars
// parked at the time.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/io/diagnostic.h"

namespace parkmap {

inline constexpr const char* kStructureCsvHeader = "x_m,y_m";

// Atomic write; throws IoError.
void save_structure_csv(const std::string& path, const std::vector<Eigen::Vector2d>& points);

// Throws InputError (file, line 1) without the header, IoError when unreadable; a malformed
// line is skipped and counted in `stats` (file and line named).
std::vector<Eigen::Vector2d> load_structure_csv(const std::string& path,
                                                ReadStats* stats = nullptr);

}  // namespace parkmap
