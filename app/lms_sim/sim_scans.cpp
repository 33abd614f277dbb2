#include "app/lms_sim/sim_scans.h"

#include "core/io/diagnostic.h"
#include "core/io/log_open.h"
#include "core/sim/presets.h"
#include "core/sim/simulator.h"

namespace parkmap::lms_sim {

std::vector<LaserScan> scans_from_log(const std::string& path, size_t max_scans) {
  auto source = open_log(path);
  std::vector<LaserScan> scans;
  while (scans.size() < max_scans) {
    auto rec = source->next();
    if (!rec) break;
    scans.push_back(std::move(rec->scan));
  }
  if (scans.empty()) throw InputError(Diagnostic{path, 0, -1, "the log has no scans"});
  return scans;
}

std::vector<LaserScan> scans_from_preset(const std::string& name, const lms::LmsVariant& variant,
                                         uint64_t seed, size_t max_scans) {
  SimOptions options;
  options.fov_deg = variant.angle_deg;
  options.resolution_deg = variant.resolution_cdeg / 100.0;
  Simulator sim(preset_layout(name), options, seed);
  std::vector<LaserScan> scans;
  while (scans.size() < max_scans) {
    auto s = sim.next();
    if (!s) break;
    scans.push_back(std::move(s->record.scan));
  }
  return scans;
}

}  // namespace parkmap::lms_sim
