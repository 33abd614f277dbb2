// parkmap record --port P [--baud B] --out FILE [--duration S] [--variant AxR] [--units cm|mm]
//                [--odom-udp PORT] [--connect-tries N]
// Records a live LMS 2xx session to the native log (core/io/native_log_writer.h) until SIGINT
// or SIGTERM, or for --duration seconds of streaming; then flushes and exits 0.
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <ostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/serial_args.h"
#include "app/cli/serial_source.h"
#include "app/cli/stop_signal.h"
#include "core/io/native_log_writer.h"

namespace parkmap::cli {

int cmd_record(const Argv& argv, std::ostream& out, std::ostream& err) {
  std::set<std::string> value_options = serial_value_options();
  value_options.insert({"port", "out", "duration"});
  const Args args(argv, value_options, {});
  if (!args.positionals().empty()) throw UsageError("unexpected argument " + args.positionals()[0]);
  const std::string port = args.required("port");
  const std::string path = args.required("out");
  const double duration_s = args.number("duration", 0.0);
  if (duration_s < 0.0) throw UsageError("--duration must be >= 0");
  SerialSourceOptions options = serial_options_from_args(args, port);

  StopSignalScope signals;
  NativeLogWriter writer(path);
  writer.comment("parkmap " PARKMAP_VERSION " recording of " + port);
  options.recorder = &writer;
  options.log = &err;
  SerialScanSource* source_ptr = nullptr;
  options.should_stop = [&] {
    return stop_requested() ||
           (duration_s > 0.0 && source_ptr && source_ptr->streaming_s() >= duration_s);
  };
  auto source = open_serial_source(options);
  source_ptr = source.get();
  int64_t scans = 0;
  try {
    while (source->next()) ++scans;
  } catch (const IoError&) {
    // Nothing worth keeping was recorded: leave no file behind.
    source.reset();
    try {
      writer.close();
    } catch (const IoError&) {
    }
    std::error_code ec;
    std::filesystem::remove(path, ec);
    throw;
  }
  const auto stats = source->connection_stats();
  const double streamed_s = source->streaming_s();
  source.reset();
  writer.close();
  char line[256];
  std::snprintf(line, sizeof line,
                "recorded %lld scans (%lld telegrams, %lld odometry) in %.1f s to %s; CRC "
                "errors %lld, reconnects %lld\n",
                static_cast<long long>(scans), static_cast<long long>(writer.telegrams()),
                static_cast<long long>(writer.odometry_lines()), streamed_s, path.c_str(),
                static_cast<long long>(stats.crc_errors), static_cast<long long>(stats.reconnects));
  out << line;
  return kExitOk;
}

}  // namespace parkmap::cli
