#pragma once
// A log read whole into memory for the studio, so playback can seek and scrub (the readers
// stream; the studio keeps the records, which are small next to the frames they produce).
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/io/gps.h"
#include "core/io/scan_source.h"

namespace parkmap::studio {

struct LoadedLog {
  std::string path;
  std::string name;
  LandmarkKind suggested_landmarks = LandmarkKind::kVehicles;
  ReadStats stats;
  std::vector<std::shared_ptr<const ScanRecord>> records;
  // Dead-reckoned robot pose of each record in the world frame (origin = the first scan's
  // pose, paper section 1): odometry if the log has it, else the reference pose, else the
  // origin.
  std::vector<Pose2> odometry_world;
  // GPS fixes that came with the log (Victoria Park's GPS.txt), for the scene's overlay; null
  // when the log has none.
  std::shared_ptr<const std::vector<GpsFix>> gps;

  int size() const { return static_cast<int>(records.size()); }
  double duration_s() const {
    return records.empty() ? 0.0 : records.back()->scan.t_s - records.front()->scan.t_s;
  }
  // The first record index whose time is >= t_s (clamped to the last).
  int index_at_time(double t_s) const;
};

// Reads every record of `source`. `progress(records_read)` is called every 256 records and
// returns false to cancel (then the log read so far is returned). Throws what the source throws.
LoadedLog load_all(ScanSource& source, const std::function<bool(int)>& progress = {});

// Appends one record (live sources), computing its world odometry pose.
void append_record(LoadedLog& log, ScanRecord record);

// The records [0, last] of a loaded log read again as a ScanSource (an export's scan points, a
// tune's cases). Keeps a reference: `log` must outlive it.
class LoadedLogSource : public ScanSource {
 public:
  LoadedLogSource(const LoadedLog& log, int last) : log_(log), end_(last + 1) {}
  explicit LoadedLogSource(const LoadedLog& log) : LoadedLogSource(log, log.size() - 1) {}
  std::optional<ScanRecord> next() override;
  const ReadStats& stats() const override { return log_.stats; }
  std::string name() const override { return log_.name; }
  LandmarkKind suggested_landmarks() const override { return log_.suggested_landmarks; }

 private:
  const LoadedLog& log_;
  int end_;
  int i_ = 0;
};

}  // namespace parkmap::studio
