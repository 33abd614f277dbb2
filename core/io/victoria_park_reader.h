#pragma once
// Streaming reader of the ACFR Victoria Park data set, straight from victoria_park_ascii.zip
// (libzip) or from its extracted folder (or the path of its LASER.txt).
//
// LASER.txt has no line breaks: records of 362 whitespace-separated numbers, t_s then 361
// ranges in metres (bearings 0..180 deg at 0.5 deg from the truck's right, i.e. -90..+90 deg in
// the sensor frame, x forward). info.txt: ranges above 80 m are "no reflection" (81.91 in the
// file), so max_range_m = 80. DRS.txt rows `t_s speed_mps steering_rad` are integrated into
// odometry at each scan time (victoria_park_odometry.h, Ackermann model); the laser's mounting
// is scan.sensor_in_robot. GPS.txt is read separately (gps.h). Suggests tree landmarks.
// Malformed records/rows are skipped and reported with the entry name and byte offset / line.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/io/line_reader.h"
#include "core/io/record_clock.h"
#include "core/io/scan_source.h"
#include "core/io/token_reader.h"
#include "core/io/victoria_park_odometry.h"

namespace parkmap {

// Opens `file` (e.g. "LASER.txt") of the data set at `path`: a zip archive, a folder, or any
// file inside the folder. Throws IoError / InputError naming the path.
std::unique_ptr<ByteSource> open_victoria_park_file(const std::string& path,
                                                    const std::string& file);

// True when `path` looks like the data set: a zip or folder containing LASER.txt and DRS.txt,
// or a file named LASER.txt. Never throws.
bool is_victoria_park(const std::string& path);

class VictoriaParkReader final : public ScanSource {
 public:
  static constexpr int kBeams = 361;
  static constexpr double kMaxRangeM = 80.0;
  static constexpr double kScanPeriodS = 0.2;  // only for times the log lacks (never, here)

  explicit VictoriaParkReader(const std::string& path, AckermannModel model = {});

  std::optional<ScanRecord> next() override;
  const ReadStats& stats() const override { return stats_; }
  std::string name() const override { return name_; }
  LandmarkKind suggested_landmarks() const override { return LandmarkKind::kTrees; }

  // DRS rows integrated so far (all of them once next() has returned nullopt).
  int64_t drs_rows() const { return drs_rows_; }

 private:
  bool read_record(ScanRecord& rec);  // false at the end
  void advance_odometry(double t_s);
  std::optional<DrsSample> next_drs();

  std::string name_;
  TokenReader laser_;
  LineReader drs_;
  ReadStats stats_;
  RecordClock clock_{kScanPeriodS};
  AckermannOdometry odometry_;
  std::optional<DrsSample> pending_;  // the first DRS row after the current time
  bool drs_done_ = false;
  int64_t drs_rows_ = 0;
  std::vector<std::string_view> f_;
  std::vector<float> ranges_;
};

}  // namespace parkmap
