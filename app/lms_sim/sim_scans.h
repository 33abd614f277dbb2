#pragma once
// What parkmap-lms-sim streams: the scans of a log (any format open_log reads) or of a car
// park simulator preset, loaded into memory once so the device can loop over them.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/scan/laser_scan.h"
#include "core/sensor/lms_variant.h"

namespace parkmap::lms_sim {

// At most `max_scans` scans. Throws IoError / InputError from open_log, and InputError when
// the log has no scan.
std::vector<LaserScan> scans_from_log(const std::string& path, size_t max_scans);

// One lap of the preset (at most `max_scans`), simulated with the variant's field of view and
// resolution. Throws InputError for an unknown preset (listing the names).
std::vector<LaserScan> scans_from_preset(const std::string& name, const lms::LmsVariant& variant,
                                         uint64_t seed, size_t max_scans);

}  // namespace parkmap::lms_sim
