#pragma once
// What `parkmap tune` searches (issue 21): a set of options, each with the range the search
// explores, mapped to the unit cube [0, 1]^n the optimiser works in. The ranges are narrower
// than the options' valid ranges (FieldSpec): they span what is sensible to try, and every
// default lies well inside (a default moved by 30 % either way stays in range).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/pipeline/params.h"

namespace parkmap {

struct TunedOption {
  std::string name;  // dotted, as in params files: "gating.support_threshold"
  double min = 0.0;  // the explored range, in the option's unit
  double max = 1.0;
  bool integer = false;  // rounded to the nearest integer when set
  // The value at u in [0, 1] of the range (clamped; integers rounded).
  double value_at(double u) const;
};

// Which options a tune explores: detection (stage 1 and 2 of section 3), the filter and the map
// (slam), or both.
enum class TuneSet { kDetection, kSlam, kAll };
std::optional<TuneSet> parse_tune_set(std::string_view text);  // "detection", "slam", "all"
const char* to_string(TuneSet set);

// The options of a set, in a fixed order (the first six of the detection set are the main
// detection options: issue 21's check moves exactly those).
std::vector<TunedOption> tune_space(TuneSet set);

// An option's value in `params`; throws std::invalid_argument for an unknown name.
double option_value(const Params& params, const std::string& name);

// `base` with each option of `space` set from x (x[i] in [0, 1], clamped; integers rounded).
Params params_at(const Params& base, const std::vector<TunedOption>& space,
                 const std::vector<double>& x);

// The unit-cube point of `params` (values outside an option's range are clamped to it).
std::vector<double> unit_point(const Params& params, const std::vector<TunedOption>& space);

}  // namespace parkmap
