#pragma once
// Streaming reader of CARMEN text logs (plain or gzip): ODOM, FLASER, ROBOTLASER1, PARAM and
// `#` comments; other message types (NEFF, SYNC, RAWLASER...) are counted as ignored.
//
//   FLASER n r_1..r_n x y theta odom_x odom_y odom_theta timestamp host logger_timestamp
//   ROBOTLASER1 (see carmen_writer.h)
//   ODOM x y theta tv rv accel timestamp host logger_timestamp
//   PARAM name value [timestamp] host logger_timestamp
//
// Each FLASER / ROBOTLASER1 line is one ScanRecord at its (first) timestamp:
// - odometry: the pose the laser line carries (FLASER odom pose; ROBOTLASER1 robot pose), i.e.
//   the odometry at the scan time. ODOM lines are checked and counted but not needed.
// - reference: FLASER's x y theta is the laser pose estimated by the logging robot (SLAM-
//   corrected in the Radish "-corrected" logs), converted to the robot pose.
// - geometry: ROBOTLASER1 carries it; FLASER follows carmen_laser_config.h (PARAM lines).
// - times: RecordClock with a 0.2 s period (5 Hz, a SICK LMS at 38400 baud) when missing.
// Malformed lines are skipped and reported (file, line, what was expected) in stats().
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/carmen_laser_config.h"
#include "core/io/line_reader.h"
#include "core/io/record_clock.h"
#include "core/io/scan_source.h"

namespace parkmap {

class CarmenReader final : public ScanSource {
 public:
  static constexpr double kSynthesizedPeriodS = 0.2;
  static constexpr long kMaxBeams = 100000;

  // Throws IoError when the file cannot be opened.
  explicit CarmenReader(const std::string& path);
  explicit CarmenReader(std::unique_ptr<ByteSource> source);

  std::optional<ScanRecord> next() override;
  const ReadStats& stats() const override { return stats_; }
  std::string name() const override;  // the file name

  // PARAM lines read so far (name -> value).
  const std::map<std::string, std::string>& params() const { return params_; }
  int64_t odom_lines() const { return odom_lines_; }

 private:
  bool parse_flaser(ScanRecord& rec);
  bool parse_robotlaser1(ScanRecord& rec);
  bool check_odom();
  void apply_param();
  bool bad(const std::string& what);  // records a skipped line, returns false
  bool ranges(size_t first, long n, double max_range_m, LaserScan& scan);

  LineReader lines_;
  std::vector<std::string_view> f_;  // fields of the current line
  ReadStats stats_;
  CarmenLaserConfig laser_;
  RecordClock clock_{kSynthesizedPeriodS};
  std::map<std::string, std::string> params_;
  int64_t odom_lines_ = 0;
};

}  // namespace parkmap
