#pragma once
// Streaming reader of DP-SLAM text logs (Duke, e.g. loop5.log): pairs of lines
//   Odometry x y theta          (metres, radians; raw dead reckoning)
//   Laser n r_0 .. r_n-1        (metres)
// Each Laser line is one ScanRecord with the latest Odometry line as its odometry. The log has
// no timestamps: scan k gets t = k * kScanPeriodS (5 Hz, a SICK LMS on a 38400-baud link), all
// counted in ReadStats::synthesized_timestamps. Geometry: 180 deg centred on the robot's
// heading (-90..+90 deg at 1 deg for 181 beams; the CARMEN FLASER rule, carmen_laser_config.h).
// Max range kMaxRangeM: the LMS runs in millimetre mode, 8.183..8.191 m are its no-return codes.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/io/line_reader.h"
#include "core/io/record_clock.h"
#include "core/io/scan_source.h"

namespace parkmap {

class DpslamReader final : public ScanSource {
 public:
  static constexpr double kScanPeriodS = 0.2;
  static constexpr double kMaxRangeM = 8.183;
  static constexpr long kMaxBeams = 100000;

  // Throws IoError when the file cannot be opened.
  explicit DpslamReader(const std::string& path);
  explicit DpslamReader(std::unique_ptr<ByteSource> source);

  std::optional<ScanRecord> next() override;
  const ReadStats& stats() const override { return stats_; }
  std::string name() const override;  // the file name

 private:
  bool parse_laser(ScanRecord& rec);
  void bad(const std::string& what);

  LineReader lines_;
  std::vector<std::string_view> f_;
  ReadStats stats_;
  RecordClock clock_{kScanPeriodS};
  std::optional<Pose2> odometry_;
};

}  // namespace parkmap
