#pragma once
// The command line of parkmap-studio (DESIGN.md):
//   parkmap-studio [[--log] LOG] [--port P [--baud B] [--odom-udp PORT]] [--params FILE]
//                  [--play [--loop]] [--frame K --screenshot OUT.png [--size WxH] [--fit-map]]
//                  [--layers a,b,...] [--screenshots DIR] [--reference-map MAP.json]
#include <QSize>
#include <optional>
#include <string>
#include <vector>

#include "widgets/scene/layer_id.h"

namespace parkmap::studio {

// Exit codes shared with the CLI (DESIGN.md): 0 ok, 1 usage, 2 bad input, 3 I/O or device.
inline constexpr int kExitOk = 0;
inline constexpr int kExitUsage = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitIo = 3;

// --frame last
inline constexpr int kLastFrame = -1;

struct StudioOptions {
  std::string log;              // empty: the bundled demo log (or the live port)
  std::string port;             // serial port of a live scanner
  int baud = 38400;             // session baud rate of the live scanner (after the handshake)
  int odom_udp_port = 0;        // > 0: live odometry as "ODOM t x y theta" on 127.0.0.1:port
  std::string params;           // a params preset (JSON) to start with
  std::string reference_map;    // an earlier visit's map.json (File > Open reference map)
  std::optional<int> frame;     // scan to show first (and to --screenshot); kLastFrame
  bool play = false;            // start playing
  bool loop = false;            // at the end of the log, play it again from the start
  std::string screenshot;       // write one PNG of the window and exit
  QSize size{1600, 1000};       // window size for screenshots
  bool fit_map = false;         // --screenshot frames the whole map so far, not the scan
  std::string screenshots_dir;  // write the README set and exit
  std::optional<std::vector<LayerId>> layers;  // visible scene layers (default: default_layers())
  bool help = false;
  bool version = false;

  bool headless() const { return !screenshot.empty() || !screenshots_dir.empty(); }
};

struct ParsedOptions {
  StudioOptions options;
  std::string error;  // non-empty: a usage error (exit 1)
};

// Parses argv without the program name.
ParsedOptions parse_studio_options(const std::vector<std::string>& args);
std::string studio_usage();

}  // namespace parkmap::studio
