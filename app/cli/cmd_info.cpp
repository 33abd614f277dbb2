#include <cstdio>
#include <nlohmann/json.hpp>
#include <ostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/io/log_open.h"
#include "core/io/log_summary.h"

namespace parkmap::cli {
namespace {

constexpr size_t kDiagnosticsShown = 5;

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// "180" or "180..361 (changes)".
std::string range_text(const ValueRange& r, int digits, const char* unit, double tolerance) {
  if (!r.seen) return "n/a";
  std::string s = fixed(r.min, digits);
  if (r.varies(tolerance)) s += ".." + fixed(r.max, digits);
  if (*unit != '\0') s += std::string(" ") + unit;
  return r.varies(tolerance) ? s + " (changes)" : s;
}

std::string count_of(int64_t n, int64_t of) {
  if (n == 0) return "no";
  return (n == of ? "yes" : "partly") + std::string(" (") + std::to_string(n) + " of " +
         std::to_string(of) + " scans)";
}

void print_text(const LogSummary& s, std::ostream& out) {
  out << "log:                    " << s.name << "\n"
      << "format:                 " << s.format << "\n"
      << "scans:                  " << s.scans << "\n"
      << "beams:                  " << range_text(s.beams, 0, "", 0.5)
      << (s.beams.seen && !s.beams.varies(0.5) ? " (constant)" : "") << "\n"
      << "field of view:          " << range_text(s.field_of_view_deg, 2, "deg", 1e-6) << "\n"
      << "angular resolution:     " << range_text(s.angular_resolution_deg, 3, "deg", 1e-6) << "\n"
      << "max range:              " << range_text(s.max_range_m, 2, "m", 1e-9) << "\n"
      << "duration:               " << fixed(s.duration_s(), 1) << " s\n"
      << "odometry:               " << count_of(s.scans_with_odometry, s.scans) << "\n"
      << "reference poses:        " << count_of(s.scans_with_reference, s.scans) << "\n"
      << "skipped lines:          " << s.stats.skipped << "\n"
      << "ignored lines:          " << s.stats.ignored << " (message types not used)\n"
      << "synthesized timestamps: " << s.stats.synthesized_timestamps << "\n"
      << "landmarks suggested:    " << landmark_kind_name(s.landmarks) << "\n";
}

nlohmann::json range_json(const ValueRange& r, bool integer = false) {
  if (!r.seen) return nullptr;
  if (integer) return {{"min", static_cast<int64_t>(r.min)}, {"max", static_cast<int64_t>(r.max)}};
  return {{"min", r.min}, {"max", r.max}};
}

void print_json(const LogSummary& s, std::ostream& out) {
  nlohmann::json diags = nlohmann::json::array();
  for (size_t i = 0; i < s.stats.diagnostics.size() && i < kDiagnosticsShown; ++i) {
    diags.push_back(s.stats.diagnostics[i].to_string());
  }
  const nlohmann::json j = {{"log", s.name},
                            {"format", s.format},
                            {"scans", s.scans},
                            {"beams", range_json(s.beams, true)},
                            {"beams_change", s.beams.varies(0.5)},
                            {"field_of_view_deg", range_json(s.field_of_view_deg)},
                            {"angular_resolution_deg", range_json(s.angular_resolution_deg)},
                            {"max_range_m", range_json(s.max_range_m)},
                            {"first_t_s", s.first_t_s},
                            {"last_t_s", s.last_t_s},
                            {"duration_s", s.duration_s()},
                            {"scans_with_odometry", s.scans_with_odometry},
                            {"scans_with_reference", s.scans_with_reference},
                            {"lines", s.stats.lines},
                            {"skipped_lines", s.stats.skipped},
                            {"ignored_lines", s.stats.ignored},
                            {"synthesized_timestamps", s.stats.synthesized_timestamps},
                            {"landmarks", landmark_kind_name(s.landmarks)},
                            {"diagnostics", diags}};
  out << j.dump(2) << "\n";
}

}  // namespace

// parkmap info LOG [--json]
int cmd_info(const Argv& argv, std::ostream& out, std::ostream& err) {
  Args args(argv, {}, {"json"});
  if (args.positionals().size() != 1) throw UsageError("expected exactly one LOG");
  const std::string& path = args.positionals()[0];
  auto source = open_log(path);  // IoError -> 3, InputError (unknown format) -> 2
  const LogSummary s = summarize_log(*source, log_format_name(*source));
  if (args.flag("json")) {
    print_json(s, out);
  } else {
    print_text(s, out);
  }
  if (s.stats.skipped > 0) {
    err << "parkmap info: " << path << ": skipped " << s.stats.skipped
        << " malformed record(s); first:\n";
    for (size_t i = 0; i < s.stats.diagnostics.size() && i < kDiagnosticsShown; ++i) {
      err << "  " << s.stats.diagnostics[i].to_string() << "\n";
    }
  }
  if (s.scans == 0) {
    err << "parkmap info: " << path << ": no scans in the log\n";
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace parkmap::cli
