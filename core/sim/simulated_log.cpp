#include "core/sim/simulated_log.h"

#include <cmath>
#include <sstream>

#include "core/io/atomic_file.h"
#include "core/io/carmen_writer.h"
#include "core/sim/gzip_ostreambuf.h"
#include "core/sim/simulator.h"

namespace parkmap {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void write_log(std::ostream& out, Simulator& sim, Truth& truth, SimulatedLogSummary& summary,
               const std::string& header) {
  CarmenWriter writer(out, "parkmap-sim");
  writer.comment(header);
  bool first = true;
  double t0 = 0.0;
  while (auto s = sim.next()) {
    if (first) t0 = s->truth_pose.t_s;
    if (!first) {
      summary.path_length_m +=
          (s->truth_pose.pose.translation() - truth.trajectory.back().pose.translation()).norm();
    }
    first = false;
    writer.write(s->record);
    truth.trajectory.push_back(s->truth_pose);
    summary.beams = s->record.scan.size();
    summary.duration_s = s->truth_pose.t_s - t0;
    summary.odometry_final_error_m =
        (s->record.odometry->pose.translation() - s->truth_pose.pose.translation()).norm();
  }
  writer.check("simulated log");
}

}  // namespace

SimulatedLogSummary write_simulated_log(const Layout& layout, const SimOptions& options,
                                        uint64_t seed, const std::string& log_path,
                                        const std::string& truth_path, const std::string& origin,
                                        const RevisitScene* revisit) {
  Simulator sim(layout, options, seed, revisit ? &revisit->scene : nullptr);
  Truth truth = sim.truth_vehicles();
  if (revisit) truth.revisit = revisit->record;
  SimulatedLogSummary summary;
  summary.scans = sim.total_scans();
  summary.vehicles = truth.vehicles.size();
  truth.trajectory.reserve(static_cast<size_t>(summary.scans));
  std::ostringstream header;
  header << "parkmap simulated car park log: " << (origin.empty() ? layout.name : origin)
         << ", seed " << seed << "\n"
         << "scanner: SICK LMS 2xx model, " << options.fov_deg << " deg at "
         << options.resolution_deg << " deg, " << 1.0 / sim.scan_period_s()
         << " scans/s, max range " << options.max_range_m << " m\n"
         << "ODOM: noisy dead-reckoned pose; the true poses are in the truth file, world frame = "
            "true pose at the first scan";
  write_file_atomically(log_path, [&](std::ostream& file) {
    if (ends_with(log_path, ".gz")) {
      GzipOstreambuf gz(file);
      std::ostream out(&gz);
      write_log(out, sim, truth, summary, header.str());
      gz.finish();
    } else {
      write_log(file, sim, truth, summary, header.str());
    }
  });
  save_truth_file(truth_path, truth);
  return summary;
}

}  // namespace parkmap
