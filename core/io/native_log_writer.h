#pragma once
// The native recording of a live LMS 2xx session: every telegram exactly as received, with
// its receive time, plus odometry, so that a session replays byte for byte
// (native_log_reader.h). Text, one record per line (plain; the reader also takes gzip):
//
//   PARKMAP_LMS 1                                       first line, the format id
//   # free text                                         comments
//   SESSION t_s variant=180x0.5 units=cm mode=0 baud=38400 port=/dev/ttyUSB0
//       the link's settings from t_s on (written at the start and after every reconnect)
//   LMS t_s 0280d602b0...                               one telegram, hex, STX..CRC
//   ODOM t_s x_m y_m theta_rad                          odometry received at t_s
//
// Times are seconds (the host clock); poses metres and radians in the odometry frame.
#include <cstdint>
#include <fstream>
#include <memory>
#include <ostream>
#include <span>
#include <string>

#include "core/geometry/pose2.h"
#include "core/sensor/lms_measurement.h"
#include "core/sensor/lms_variant.h"

namespace parkmap {

inline constexpr const char* kNativeLogMagic = "PARKMAP_LMS 1";

struct NativeSession {
  lms::LmsVariant variant;
  lms::LmsUnits units = lms::LmsUnits::kCm;
  uint8_t measuring_mode = 0;
  int baud = 0;      // informational
  std::string port;  // informational, no whitespace (replaced by '_')
};

class NativeLogWriter {
 public:
  // Records into `path` through `path` + ".part", renamed to `path` by close(): an interrupted
  // recording never leaves a truncated file under the final name (the .part file keeps what
  // was flushed). Throws IoError naming the path when it cannot be created.
  explicit NativeLogWriter(const std::string& path);
  // Writes to a stream the caller owns (no rename).
  explicit NativeLogWriter(std::ostream& out);
  // Closes if close() was not called; errors are swallowed (call close() to see them).
  ~NativeLogWriter();
  NativeLogWriter(const NativeLogWriter&) = delete;
  NativeLogWriter& operator=(const NativeLogWriter&) = delete;

  void comment(const std::string& text);
  void session(double t_s, const NativeSession& s);
  void telegram(double t_s, std::span<const uint8_t> raw);
  void odometry(double t_s, const Pose2& pose);
  // Pushes buffered lines to the file (e.g. once a second while recording).
  void flush();
  // Flushes, closes and renames the .part file; throws IoError naming the path on failure.
  void close();

  int64_t telegrams() const { return telegrams_; }
  int64_t odometry_lines() const { return odometry_; }
  const std::string& path() const { return path_; }

 private:
  void check() const;

  std::string path_;
  std::string part_path_;
  std::unique_ptr<std::ofstream> file_;
  std::ostream* out_;
  bool closed_ = false;
  int64_t telegrams_ = 0;
  int64_t odometry_ = 0;
};

}  // namespace parkmap
