#pragma once
// Command-line options shared by the commands that talk to a live scanner (`record`,
// `run --port`): --baud B, --variant AxR, --units cm|mm, --odom-udp PORT, --connect-tries N.
#include <set>
#include <string>

#include "app/cli/args.h"
#include "app/cli/serial_source.h"

namespace parkmap::cli {

// Option names (without "--") that take a value.
const std::set<std::string>& serial_value_options();
// Fills the serial source options from parsed arguments and the port; UsageError on bad values.
SerialSourceOptions serial_options_from_args(const Args& args, const std::string& port);

}  // namespace parkmap::cli
