#include "app/lms_sim/lms_sim_cli.h"

#include "app/cli/args.h"
#include "app/lms_sim/lms_sim_server.h"
#include "app/lms_sim/sim_scans.h"
#include "core/io/diagnostic.h"

namespace parkmap::lms_sim {

namespace {

constexpr const char* kUsage =
    "Usage: parkmap-lms-sim [--log FILE | --preset NAME] [--tty PATH | --link PATH]\n"
    "                       [--variant 180x0.5] [--interlaced] [--corrupt-rate R] [--drop-rate R]\n"
    "                       [--garbage-rate R] [--nak-rate R] [--disconnect-after S] [--offline "
    "S]\n"
    "                       [--disconnect-mode power|unplug] [--seed N] [--scans N]\n"
    "                       [--no-baud-emulation]\n"
    "A simulated SICK LMS 2xx. Without --tty it opens a pseudo-terminal and prints its path\n"
    "('pty: /dev/pts/N'); --link makes a stable symlink to it. It answers the LMS 2xx commands\n"
    "(operating modes, baud switch, status, variant, configuration), starts at 9600 baud and\n"
    "streams the scans of --log (any log parkmap reads) or of a simulator --preset (default\n"
    "surface-lot) at the variant's real rate. Rates R are probabilities: per telegram for\n"
    "--corrupt-rate (one flipped bit), --drop-rate and --garbage-rate (1-32 random bytes before\n"
    "it), per request for --nak-rate. --disconnect-after S: after S s of streaming the scanner\n"
    "loses power (or with --disconnect-mode unplug, the port disappears) for --offline s\n"
    "(default 2), and again every S s of streaming.\n";

double rate(const cli::Args& a, const std::string& name) {
  const double r = a.number(name, 0.0);
  if (r < 0.0 || r > 1.0) throw cli::UsageError("--" + name + " must be in 0..1");
  return r;
}

}  // namespace

int run_lms_sim(const std::vector<std::string>& argv, std::ostream& out, std::ostream& err,
                const std::atomic<bool>& stop) {
  for (const auto& a : argv) {
    if (a == "--help" || a == "-h") {
      out << kUsage;
      return cli::kExitOk;
    }
    if (a == "--version") {
      out << "parkmap-lms-sim " << PARKMAP_VERSION << "\n";
      return cli::kExitOk;
    }
  }
  try {
    const cli::Args args(
        argv,
        {"log", "preset", "tty", "link", "variant", "corrupt-rate", "drop-rate", "garbage-rate",
         "nak-rate", "disconnect-after", "offline", "disconnect-mode", "seed", "scans"},
        {"interlaced", "no-baud-emulation"});
    if (!args.positionals().empty())
      throw cli::UsageError("unexpected argument " + args.positionals()[0]);
    if (args.value("log") && args.value("preset"))
      throw cli::UsageError("give --log or --preset, not both");
    if (args.value("tty") && args.value("link"))
      throw cli::UsageError("--link needs a pty (no --tty)");
    LmsSimOptions o;
    const std::string variant_text = args.value("variant").value_or("180x0.5");
    const auto variant = lms::LmsVariant::parse(variant_text);
    if (!variant) {
      throw cli::UsageError("--variant " + variant_text +
                            ": expected 180x1, 180x0.5, 100x1, 100x0.5 or 100x0.25");
    }
    o.variant = *variant;
    o.interlaced = args.flag("interlaced");
    o.corrupt_rate = rate(args, "corrupt-rate");
    o.drop_rate = rate(args, "drop-rate");
    o.garbage_rate = rate(args, "garbage-rate");
    o.nak_rate = rate(args, "nak-rate");
    o.disconnect_after_s = args.number("disconnect-after", -1.0);
    o.offline_s = args.number("offline", 2.0);
    if (o.offline_s < 0.0) throw cli::UsageError("--offline must be >= 0");
    const std::string mode = args.value("disconnect-mode").value_or("power");
    if (mode != "power" && mode != "unplug")
      throw cli::UsageError("--disconnect-mode is power or unplug");
    o.disconnect_mode = mode == "unplug" ? DisconnectMode::kUnplug : DisconnectMode::kPowerCycle;
    if (o.disconnect_mode == DisconnectMode::kUnplug && args.value("tty")) {
      throw cli::UsageError("--disconnect-mode unplug needs a pty (no --tty)");
    }
    o.emulate_baud = !args.flag("no-baud-emulation");
    o.seed = static_cast<uint64_t>(args.integer("seed", 1));
    const long max_scans = args.integer("scans", 20000);
    if (max_scans < 1) throw cli::UsageError("--scans must be >= 1");

    std::vector<LaserScan> scans =
        args.value("log") ? scans_from_log(*args.value("log"), static_cast<size_t>(max_scans))
                          : scans_from_preset(args.value("preset").value_or("surface-lot"),
                                              o.variant, o.seed, static_cast<size_t>(max_scans));

    SimPort port = args.value("tty") ? SimPort::open_tty(*args.value("tty"))
                                     : SimPort::open_pty(args.value("link").value_or(""));
    out << (port.is_pty() ? "pty: " : "tty: ") << port.host_path() << "\n";
    if (!port.link().empty()) out << "link: " << port.link() << "\n";
    out << "scans: " << scans.size() << "\n" << std::flush;
    LmsSimServer server(std::move(port), std::move(scans), o, [&err](const std::string& s) {
      err << "parkmap-lms-sim: " << s << "\n" << std::flush;
    });
    server.run(stop);
    const LmsSimStats s = server.stats();
    err << "parkmap-lms-sim: " << s.scans_sent << " scans, " << s.telegrams_sent << " telegrams, "
        << s.corrupted << " corrupted, " << s.dropped << " dropped, " << s.naks << " NAKs, "
        << s.disconnects << " disconnects\n";
    return cli::kExitOk;
  } catch (const cli::UsageError& e) {
    err << "parkmap-lms-sim: " << e.what() << "\n" << kUsage;
    return cli::kExitUsage;
  } catch (const InputError& e) {
    err << "parkmap-lms-sim: " << e.what() << "\n";
    return cli::kExitBadInput;
  } catch (const IoError& e) {
    err << "parkmap-lms-sim: " << e.what() << "\n";
    return cli::kExitIo;
  } catch (const std::runtime_error& e) {
    err << "parkmap-lms-sim: " << e.what() << "\n";
    return cli::kExitIo;
  }
}

}  // namespace parkmap::lms_sim
