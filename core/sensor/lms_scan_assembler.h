#pragma once
// From 0xB0 measured values to full scans of a variant, and back (for the device simulator).
// Interlaced 0.5/0.25 deg scans may arrive as partial scans at 1 deg spacing, partial k
// offset by k * 0.25 deg; a full scan is complete when every partial of one mirror cycle
// (indices 0 and 2 at 0.5 deg; 0, 1, 2, 3 at 0.25 deg) has arrived in order.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/scan/laser_scan.h"
#include "core/sensor/lms_measurement.h"
#include "core/sensor/lms_variant.h"

namespace parkmap::lms {

// Beam indices of the full scan that partial scan `partial_index` carries, in order.
std::vector<int> partial_beams(const LmsVariant& variant, int partial_index);
// Partial-scan indices of one cycle of the variant ({0} at 1 deg).
std::vector<int> partial_indices(const LmsVariant& variant);

class ScanAssembler {
 public:
  explicit ScanAssembler(const LmsVariant& variant = {});
  // Changes the variant and drops any cycle in progress.
  void set_variant(const LmsVariant& variant);
  const LmsVariant& variant() const { return variant_; }

  // Adds one telegram's values. Returns the full scan's raw values (beam_count() of them) when
  // `m` completes one. A telegram that does not fit the variant returns nullopt with `error`
  // set; an interrupted partial cycle is dropped and counted in incomplete_cycles().
  std::optional<std::vector<uint16_t>> add(const MeasuredValues& m, std::string& error);
  int64_t incomplete_cycles() const { return incomplete_; }

 private:
  LmsVariant variant_;
  std::vector<uint16_t> pending_;
  int next_partial_ = -1;  // position in partial_indices() expected next, -1 = none in progress
  int64_t incomplete_ = 0;
};

// A full scan's raw values as a LaserScan in the sensor frame (x forward, y left): beam 0 at
// angle_min_rad(), ranges in metres. Error codes and zero give invalid beams whose range is
// set to max_range_m, the first error code times the unit (81.83 m in cm, 8.183 m in mm).
LaserScan to_laser_scan(std::span<const uint16_t> values, const LmsVariant& variant, LmsUnits units,
                        uint8_t measuring_mode, double t_s);

// The raw values a scanner of `variant` would send for `scan`: each beam takes the range of
// the scan's beam nearest in bearing (within half a beam step of either scan; none -> no
// return), rounded to the unit; invalid beams, ranges beyond the mode's range or not
// representable become the no-return code.
std::vector<uint16_t> to_values(const LaserScan& scan, const LmsVariant& variant, LmsUnits units,
                                uint8_t measuring_mode);

// The full scan split into the partial telegrams of one interlaced cycle (one telegram, not
// partial, at 1 deg or when `interlaced` is false).
std::vector<MeasuredValues> to_telegram_values(std::span<const uint16_t> values,
                                               const LmsVariant& variant, LmsUnits units,
                                               bool interlaced);

}  // namespace parkmap::lms
