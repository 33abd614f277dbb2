#pragma once
// GPS fixes kept for evaluating trajectories (Victoria Park's GPS.txt).
#include <string>
#include <vector>

#include "core/geometry/gps_fix.h"
#include "core/io/diagnostic.h"

namespace parkmap {

// Reads Victoria Park's GPS.txt from the data set's zip, its folder, or the GPS.txt file itself
// (open_victoria_park_file). Rows are `t_s lat_m lon_m` (Documentation.txt: "TimeGPS GPSLat
// GPSLon", metres): x_m = lon_m (east), y_m = lat_m (north), a right-handed frame. Checked
// against the DRS dead reckoning: a rigid fit over the first 300 s leaves 2.6 m RMS with this
// order and 9.6 m with the columns swapped (a mirror image). The receiver failed at times
// (info.txt): expect gaps and jumps; the fixes are returned as they are. Malformed rows are skipped
// and counted in `stats` when given. Throws IoError / InputError when the file cannot be opened.
std::vector<GpsFix> read_victoria_gps(const std::string& path, ReadStats* stats = nullptr);

}  // namespace parkmap
