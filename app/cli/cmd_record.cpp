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
#include "core/io/native_log_writer.h"

namespace parkmap::cli {

namespace {

volatile std::sig_atomic_t g_interrupted = 0;
void on_signal(int) { g_interrupted = 1; }

// Installs SIGINT/SIGTERM handlers for the lifetime of the object and restores the old ones.
class SignalScope {
 public:
  SignalScope() {
    g_interrupted = 0;
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~SignalScope() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

}  // namespace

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

  SignalScope signals;
  NativeLogWriter writer(path);
  writer.comment("parkmap " PARKMAP_VERSION " recording of " + port);
  options.recorder = &writer;
  options.log = &err;
  SerialScanSource* source_ptr = nullptr;
  options.should_stop = [&] {
    return g_interrupted != 0 ||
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
