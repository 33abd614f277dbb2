// parkmap detect LOG --scan K [--json] [--params FILE]
// parkmap detect LOG --out DIR [--every N] [--params FILE]
// Vehicle detection (paper section 3) on a log. With --scan K (0-based record index) it prints
// the hypotheses of that scan: stage-1 peak, estimated box, score (log histogram value),
// support (eq. 1 / (L l)), whether stage 2 accepted it and why not. With --out it runs every
// (N-th) scan and writes DIR/detections.csv atomically, one row per hypothesis:
//   scan,t_s,stage,x_m,y_m,theta_rad,score,support,accepted,reason
// where stage is 2 for a hypothesis stage 2 accepted (pose: its refined box) and 1 for a stage-1
// hypothesis stage 2 rejected (pose: the histogram peak's box), so the stage-1 output is every
// row and the stage-2 output the rows with stage 2. Poses are in the sensor frame of the scan
// (x forward, y left), theta = the long axis in (-pi/2, pi/2]. A progress bar goes to stderr
// when it is a terminal.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <ostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/progress_bar.h"
#include "core/detection/vehicle_detector.h"
#include "core/io/atomic_file.h"
#include "core/io/log_open.h"
#include "core/io/params_json.h"

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;

std::string num(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

nlohmann::json pose_json(const Pose2& p) {
  return {{"x_m", p.x}, {"y_m", p.y}, {"theta_rad", p.theta}};
}

void print_json(int64_t k, const LaserScan& scan, const Detection& d, std::ostream& out) {
  nlohmann::json segments = nlohmann::json::array();
  for (const Segment& s : d.segments) {
    segments.push_back({{"a", {s.a.x(), s.a.y()}},
                        {"b", {s.b.x(), s.b.y()}},
                        {"first_beam", s.first_beam},
                        {"last_beam", s.last_beam}});
  }
  nlohmann::json hyps = nlohmann::json::array();
  for (const VehicleHypothesis& h : d.hypotheses) {
    nlohmann::json j = pose_json(h.box.pose);
    j["length_m"] = h.box.length_m;
    j["width_m"] = h.box.width_m;
    j["peak"] = pose_json(h.peak_pose);
    j["score"] = h.score;
    j["support"] = h.support;
    j["filtered_segments"] = h.filtered_segments;
    j["beams_through"] = h.beams_through;
    j["no_return_beams"] = h.no_return_beams;
    j["accepted"] = h.accepted;
    j["reason"] = to_string(h.reason);
    hyps.push_back(std::move(j));
  }
  const nlohmann::json j = {{"scan", k},
                            {"t_s", d.t_s},
                            {"beams", scan.size()},
                            {"clusters", d.clusters.size()},
                            {"segments", std::move(segments)},
                            {"hypotheses", std::move(hyps)},
                            {"accepted", d.accepted_count()},
                            {"frame", "sensor (x forward, y left)"}};
  out << j.dump(2) << "\n";
}

void print_table(int64_t k, const LaserScan& scan, const Detection& d, std::ostream& out) {
  out << "scan " << k << " t_s=" << num(d.t_s, 3) << ": " << scan.size() << " beams, "
      << d.clusters.size() << " clusters, " << d.segments.size() << " segments, "
      << d.hypotheses.size() << " hypotheses, " << d.accepted_count() << " accepted\n"
      << "poses in the sensor frame (x forward, y left); theta = long axis\n";
  char line[256];
  std::snprintf(line, sizeof line, "%3s %8s %8s %9s %8s %8s %8s %9s  %s\n", "#", "x_m", "y_m",
                "theta_deg", "len_m", "score", "support", "accepted", "reason");
  out << line;
  for (size_t i = 0; i < d.hypotheses.size(); ++i) {
    const VehicleHypothesis& h = d.hypotheses[i];
    std::snprintf(line, sizeof line, "%3zu %8.2f %8.2f %9.1f %8.2f %8.2f %8.3f %9s  %s\n", i,
                  h.box.pose.x, h.box.pose.y, rad2deg(h.box.pose.theta), h.box.length_m, h.score,
                  h.support, h.accepted ? "yes" : "no", to_string(h.reason));
    out << line;
  }
}

int detect_one(ScanSource& source, VehicleDetector& detector, long k, bool json,
               std::ostream& out) {
  for (long i = 0; auto r = source.next(); ++i) {
    if (i != k) continue;
    const Detection d = detector.detect(r->scan);
    if (json) {
      print_json(k, r->scan, d, out);
    } else {
      print_table(k, r->scan, d, out);
    }
    return kExitOk;
  }
  throw InputError(source.name() + ": no scan " + std::to_string(k) + " (the log has fewer)");
}

struct CsvTotals {
  int64_t scans = 0, rows = 0, accepted = 0;
};

// Streams the CSV rows of every `every`-th scan into `csv`.
CsvTotals write_csv(ScanSource& source, VehicleDetector& detector, long every, ProgressBar& bar,
                    std::ostream& csv) {
  CsvTotals n;
  csv << "scan,t_s,stage,x_m,y_m,theta_rad,score,support,accepted,reason\n";
  char line[256];
  for (int64_t i = 0; auto r = source.next(); ++i) {
    bar.update(i);
    if (i % every != 0) continue;
    const Detection d = detector.detect(r->scan);
    ++n.scans;
    for (const VehicleHypothesis& h : d.hypotheses) {
      std::snprintf(line, sizeof line, "%lld,%.6f,%d,%.4f,%.4f,%.5f,%.4f,%.4f,%d,%s\n",
                    static_cast<long long>(i), d.t_s, h.accepted ? 2 : 1, h.box.pose.x,
                    h.box.pose.y, h.box.pose.theta, h.score, h.support, h.accepted ? 1 : 0,
                    to_string(h.reason));
      csv << line;
      ++n.rows;
      n.accepted += h.accepted ? 1 : 0;
    }
  }
  return n;
}

}  // namespace

int cmd_detect(const Argv& argv, std::ostream& out, std::ostream& err) {
  const Args args(argv, {"scan", "out", "every", "params"}, {"json"});
  if (args.positionals().size() != 1) throw UsageError("expected exactly one LOG");
  const bool one = args.value("scan").has_value();
  if (one == args.value("out").has_value()) {
    throw UsageError("expected exactly one of --scan K and --out DIR");
  }
  if (one && args.value("every")) throw UsageError("--every goes with --out, not --scan");
  if (!one && args.flag("json")) throw UsageError("--json goes with --scan, not --out");
  const Params params = args.value("params") ? load_params_file(*args.value("params")) : Params{};
  const std::string& log = args.positionals()[0];
  auto source = open_log(log);
  VehicleDetector detector(params.vehicle, params.segmentation, params.histogram, params.gating,
                           params.structure);

  if (one) {
    const long k = args.integer("scan", 0);
    if (k < 0) throw UsageError("--scan: expected a scan index >= 0");
    return detect_one(*source, detector, k, args.flag("json"), out);
  }
  const long every = args.integer("every", 1);
  if (every < 1) throw UsageError("--every: expected a positive integer");
  const fs::path dir = *args.value("out");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw IoError("cannot create output folder " + dir.string() + ": " + ec.message());
  }
  // A bar only for a person watching: stderr is the process's terminal.
  const bool tty = &err == &std::cerr && isatty(STDERR_FILENO);
  int64_t total = 0;
  if (tty) {
    for (auto counter = open_log(log); counter->next();) ++total;
  }
  ProgressBar bar(tty ? &err : nullptr, total);
  const std::string csv = (dir / "detections.csv").string();
  CsvTotals n;
  write_file_atomically(csv, [&](std::ostream& o) {
    n = write_csv(*source, detector, every, bar, o);
    // An empty log leaves no file behind: the error names it instead.
    if (n.scans == 0) throw InputError(source->name() + ": no scans to detect on");
  });
  bar.update(total, true);
  if (source->stats().skipped > 0) {
    err << "parkmap detect: skipped " << source->stats().skipped
        << " malformed record(s), first: " << source->stats().diagnostics.front().to_string()
        << "\n";
  }
  out << "detect: " << n.scans << " scans, " << n.rows << " hypotheses, " << n.accepted
      << " accepted -> " << csv << "\n";
  return kExitOk;
}

}  // namespace parkmap::cli
