#pragma once
// Opens any supported log by sniffing its content: CARMEN text (optionally gzip), the Victoria
// Park zip (or its extracted folder / LASER.txt), DP-SLAM text, and the native LMS recording.
#include <memory>
#include <string>

#include "core/io/scan_source.h"

namespace parkmap {

// Throws IoError when the file cannot be opened, InputError when no format matches.
std::unique_ptr<ScanSource> open_log(const std::string& path);

// The format of a source opened by open_log: "CARMEN", "DP-SLAM", "Victoria Park", "native LMS
// recording", or "unknown" for other sources.
std::string log_format_name(const ScanSource& source);

}  // namespace parkmap
