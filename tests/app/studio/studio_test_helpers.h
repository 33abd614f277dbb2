#pragma once
// Test fixtures for the studio: a small CARMEN log of a robot driving through a rectangular
// room, with known geometry, so views can be checked at known pixels.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/io/scan_record.h"

namespace parkmap::test {

// The room: walls on the rectangle [kRoomX0, kRoomX1] x [kRoomY0, kRoomY1] (metres).
inline constexpr double kRoomX0 = -8.0, kRoomX1 = 14.0, kRoomY0 = -6.0, kRoomY1 = 6.0;

// Scan `i` of the room log: robot at (0.5 i, 0, 0.02 i) at t = 100 + 0.1 i, 181 beams over
// 180 degrees, ranges ray-cast to the walls.
ScanRecord room_record(int i);

// Writes `scans` records of the room log as CARMEN to `path` (overwritten); the scans listed in
// `blank` have no returns (every beam at max range).
void write_room_log(const std::string& path, int scans, const std::vector<int>& blank = {});

// A fresh temporary folder for one test process, named after `name` and the process id.
std::string temp_dir(const std::string& name);

}  // namespace parkmap::test
