#pragma once
// Turns the scanner's telegrams into LaserScans, tracking what the telegrams themselves say
// about the geometry: an accepted variant reply (0xBB) sets the variant, a configuration reply
// (0xF4, or an accepted 0xF7) the measuring mode. The live connection and the native-log
// reader both use it, so a recording replays to the very scans seen live. Not thread-safe.
#include <cstdint>
#include <optional>
#include <string>

#include "core/scan/laser_scan.h"
#include "core/sensor/lms_scan_assembler.h"
#include "core/sensor/lms_telegram.h"

namespace parkmap::lms {

class LmsScanDecoder {
 public:
  explicit LmsScanDecoder(const LmsVariant& variant = {}, uint8_t measuring_mode = 0);

  void set_variant(const LmsVariant& v) { assembler_.set_variant(v); }
  void set_measuring_mode(uint8_t m) { measuring_mode_ = m; }
  const LmsVariant& variant() const { return assembler_.variant(); }
  uint8_t measuring_mode() const { return measuring_mode_; }

  // A full scan stamped `t_s` when `t` completes one; nullopt otherwise. A measured-values
  // telegram that cannot be used returns nullopt with `error` set (and is counted).
  std::optional<LaserScan> on_telegram(const Telegram& t, double t_s, std::string& error);

  int64_t scans() const { return scans_; }
  int64_t rejected() const { return rejected_; }
  int64_t incomplete_cycles() const { return assembler_.incomplete_cycles(); }

 private:
  ScanAssembler assembler_;
  uint8_t measuring_mode_;
  int64_t scans_ = 0;
  int64_t rejected_ = 0;
};

}  // namespace parkmap::lms
