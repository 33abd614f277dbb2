#include "app/studio/loaded_log.h"

#include <algorithm>

namespace parkmap::studio {

int LoadedLog::index_at_time(double t_s) const {
  const auto it = std::lower_bound(records.begin(), records.end(), t_s,
                                   [](const auto& r, double t) { return r->scan.t_s < t; });
  const auto i = static_cast<int>(it - records.begin());
  return std::clamp(i, 0, std::max(0, size() - 1));
}

void append_record(LoadedLog& log, ScanRecord record) {
  // World frame = pose of the first scan: express every pose relative to the first one.
  const auto raw_pose = [](const ScanRecord& r) -> std::optional<Pose2> {
    if (r.odometry) return r.odometry->pose;
    if (r.reference) return *r.reference;
    return std::nullopt;
  };
  Pose2 world;
  if (const auto p = raw_pose(record)) {
    if (log.records.empty()) {
      world = Pose2{};
    } else if (const auto first = raw_pose(*log.records.front())) {
      world = first->between(*p);
    }
  } else if (!log.odometry_world.empty()) {
    world = log.odometry_world.back();  // no pose in this record: assume it did not move
  }
  log.odometry_world.push_back(world);
  log.records.push_back(std::make_shared<const ScanRecord>(std::move(record)));
}

std::optional<ScanRecord> LoadedLogSource::next() {
  if (i_ >= end_ || i_ >= log_.size()) return std::nullopt;
  return *log_.records[static_cast<size_t>(i_++)];
}

LoadedLog load_all(ScanSource& source, const std::function<bool(int)>& progress) {
  LoadedLog log;
  log.name = source.name();
  log.suggested_landmarks = source.suggested_landmarks();
  while (auto r = source.next()) {
    append_record(log, std::move(*r));
    if (progress && log.size() % 256 == 0 && !progress(log.size())) break;
  }
  log.stats = source.stats();
  return log;
}

}  // namespace parkmap::studio
