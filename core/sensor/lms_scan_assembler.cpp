#include "core/sensor/lms_scan_assembler.h"

#include <cmath>

namespace parkmap::lms {

std::vector<int> partial_indices(const LmsVariant& variant) {
  switch (variant.partials()) {
    case 2:
      return {0, 2};
    case 4:
      return {0, 1, 2, 3};
    default:
      return {0};
  }
}

std::vector<int> partial_beams(const LmsVariant& variant, int partial_index) {
  std::vector<int> beams;
  const int offset_cdeg = partial_index * 25;
  for (int j = 0; j < variant.beam_count(); ++j) {
    if ((j * variant.resolution_cdeg) % 100 == offset_cdeg) beams.push_back(j);
  }
  return beams;
}

ScanAssembler::ScanAssembler(const LmsVariant& variant) { set_variant(variant); }

void ScanAssembler::set_variant(const LmsVariant& variant) {
  variant_ = variant;
  pending_.assign(static_cast<size_t>(variant.beam_count()), 0);
  next_partial_ = -1;
}

std::optional<std::vector<uint16_t>> ScanAssembler::add(const MeasuredValues& m,
                                                        std::string& error) {
  const std::vector<int> cycle = partial_indices(variant_);
  if (!m.partial || cycle.size() == 1) {
    if (static_cast<int>(m.values.size()) != variant_.beam_count()) {
      error = "scan has " + std::to_string(m.values.size()) + " values, variant " +
              variant_.to_string() + " expects " + std::to_string(variant_.beam_count());
      return std::nullopt;
    }
    if (next_partial_ >= 0) ++incomplete_;
    next_partial_ = -1;
    return m.values;
  }
  const std::vector<int> beams = partial_beams(variant_, m.partial_index);
  if (beams.empty() || beams.size() != m.values.size()) {
    error = "partial scan " + std::to_string(m.partial_index) + " has " +
            std::to_string(m.values.size()) + " values, variant " + variant_.to_string() +
            " expects " + std::to_string(beams.size());
    return std::nullopt;
  }
  // A new cycle starts at its first partial; anything out of order drops the cycle.
  if (m.partial_index == cycle.front()) {
    if (next_partial_ >= 0) ++incomplete_;
    next_partial_ = 0;
  } else if (next_partial_ < 0 || cycle[static_cast<size_t>(next_partial_)] != m.partial_index) {
    if (next_partial_ >= 0) ++incomplete_;
    next_partial_ = -1;
    return std::nullopt;
  }
  for (size_t i = 0; i < beams.size(); ++i) pending_[static_cast<size_t>(beams[i])] = m.values[i];
  ++next_partial_;
  if (next_partial_ < static_cast<int>(cycle.size())) return std::nullopt;
  next_partial_ = -1;
  return pending_;
}

LaserScan to_laser_scan(std::span<const uint16_t> values, const LmsVariant& variant, LmsUnits units,
                        uint8_t measuring_mode, double t_s) {
  LaserScan scan;
  scan.t_s = t_s;
  scan.angle_min_rad = variant.angle_min_rad();
  scan.angle_increment_rad = variant.resolution_rad();
  const uint16_t mask = range_mask(measuring_mode);
  const uint16_t first_error = first_error_code(measuring_mode);
  const double unit = unit_m(units);
  scan.max_range_m = first_error * unit;
  scan.ranges_m.resize(values.size());
  scan.valid.resize(values.size());
  for (size_t i = 0; i < values.size(); ++i) {
    const uint16_t v = values[i] & mask;
    const bool ok = v > 0 && v < first_error;
    scan.ranges_m[i] = ok ? static_cast<float>(v * unit) : static_cast<float>(scan.max_range_m);
    scan.valid[i] = ok ? 1 : 0;
  }
  return scan;
}

std::vector<uint16_t> to_values(const LaserScan& scan, const LmsVariant& variant, LmsUnits units,
                                uint8_t measuring_mode) {
  const int n = variant.beam_count();
  const uint16_t no_return = no_return_code(measuring_mode);
  const uint16_t first_error = first_error_code(measuring_mode);
  const double unit = unit_m(units);
  std::vector<uint16_t> values(static_cast<size_t>(n), no_return);
  if (scan.ranges_m.empty()) return values;
  const double step = scan.angle_increment_rad;
  const double tolerance = 0.5 * std::max(std::abs(step), variant.resolution_rad()) + 1e-9;
  for (int j = 0; j < n; ++j) {
    const double a = variant.angle_min_rad() + j * variant.resolution_rad();
    int i = 0;
    if (std::abs(step) > 1e-12) i = static_cast<int>(std::lround((a - scan.angle_min_rad) / step));
    if (i < 0 || i >= scan.size() || std::abs(scan.angle(i) - a) > tolerance) continue;
    if (!scan.is_valid(i) || !(scan.ranges_m[static_cast<size_t>(i)] < scan.max_range_m)) continue;
    const long code = std::lround(scan.ranges_m[static_cast<size_t>(i)] / unit);
    if (code > 0 && code < first_error)
      values[static_cast<size_t>(j)] = static_cast<uint16_t>(code);
  }
  return values;
}

std::vector<MeasuredValues> to_telegram_values(std::span<const uint16_t> values,
                                               const LmsVariant& variant, LmsUnits units,
                                               bool interlaced) {
  std::vector<MeasuredValues> out;
  if (!interlaced || variant.partials() == 1) {
    MeasuredValues m;
    m.units = units;
    m.values.assign(values.begin(), values.end());
    out.push_back(std::move(m));
    return out;
  }
  for (const int k : partial_indices(variant)) {
    MeasuredValues m;
    m.units = units;
    m.partial = true;
    m.partial_index = k;
    for (const int j : partial_beams(variant, k))
      m.values.push_back(values[static_cast<size_t>(j)]);
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace parkmap::lms
