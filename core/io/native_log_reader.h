#pragma once
// Reads the native LMS recording (format in native_log_writer.h), plain or gzip, streaming.
// Two levels: next_entry() gives the recorded lines (telegram bytes exactly as received,
// odometry, session settings); next() is the ScanSource view, decoding the telegrams with the
// same LmsScanDecoder the live connection uses, so a recording replays to the very scans seen
// live. A scan's odometry is the latest ODOM line before it. Scan times are the receive times
// made strictly increasing (record_clock.h: a host clock stepping back gives a made-up time,
// counted in stats().synthesized_timestamps). Malformed lines (bad hex, CRC
// mismatch, a scan that does not fit the variant, bad numbers) are skipped and reported with
// file and line in stats(). Not thread-safe.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/io/line_reader.h"
#include "core/io/native_log_writer.h"
#include "core/io/record_clock.h"
#include "core/io/scan_source.h"
#include "core/sensor/lms_scan_decoder.h"

namespace parkmap {

struct NativeEntry {
  enum class Kind { kSession, kTelegram, kOdometry };
  Kind kind = Kind::kTelegram;
  double t_s = 0.0;
  std::vector<uint8_t> bytes;  // kTelegram: the frame STX..CRC (its CRC checked)
  Pose2 pose;                  // kOdometry
  NativeSession session;       // kSession
  int64_t line = 0;
};

// True when the file (plain or gzip) starts with the native format id. Never throws.
bool is_native_log(const std::string& path);

class NativeLogReader final : public ScanSource {
 public:
  // Period of made-up scan times: one mirror turn of an LMS 2xx (75 Hz).
  static constexpr double kSynthesizedPeriodS = 1.0 / 75.0;

  // Throws IoError when the file cannot be opened, InputError when its first line is not
  // kNativeLogMagic.
  explicit NativeLogReader(const std::string& path);

  std::optional<NativeEntry> next_entry();
  std::optional<ScanRecord> next() override;
  const ReadStats& stats() const override { return stats_; }
  std::string name() const override { return lines_.name(); }

  // Settings of the latest SESSION line (defaults before the first).
  const NativeSession& session() const { return session_; }

 private:
  bool bad(const std::string& what);
  bool parse_session(NativeEntry& e);

  LineReader lines_;
  std::vector<std::string_view> f_;
  ReadStats stats_;
  NativeSession session_;
  lms::LmsScanDecoder decoder_;
  std::optional<Odometry> odometry_;
  RecordClock clock_{kSynthesizedPeriodS, EqualTimes::kBatchedReceiveTimes};
};

}  // namespace parkmap
