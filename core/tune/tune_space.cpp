#include "core/tune/tune_space.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/io/params_json.h"

namespace parkmap {
namespace {

// Detection (section 3): the first six are the options an engineer moves first (the histogram's
// peak threshold, the gating boxes of 3.2, the support threshold of eq. 1, edge growth and the
// inside share); then the edge filter's spacing, the free-space box, the histogram's spreads and
// the structure check on side continuation (issue 19).
const std::vector<TunedOption> kDetection = {
    {"histogram.peak_threshold", 1.0, 8.0, false},
    {"gating.support_threshold", 0.02, 0.3, false},
    {"gating.inner_ratio", 0.5, 0.95, false},
    {"gating.outer_ratio", 1.05, 1.6, false},
    {"gating.endpoint_join_m", 0.1, 1.2, false},
    {"gating.min_inside_fraction", 0.4, 1.0, false},
    {"gating.max_point_spacing_m", 0.15, 1.0, false},
    {"gating.free_space_length_ratio", 0.3, 0.9, false},
    {"gating.free_space_width_ratio", 0.4, 1.0, false},
    {"histogram.sigma_distance_m", 0.03, 0.2, false},
    {"histogram.sigma_angle_rad", 0.02, 0.15, false},
    {"structure.side_continuation_m", 0.3, 3.0, false},
};

// The filter's observation model and association (section 2's FastSLAM), the landmarks'
// evidence, and the map's entry rules (section 4) and refinement.
const std::vector<TunedOption> kSlam = {
    {"slam.obs_sigma_xy_m", 0.05, 0.3, false},
    {"slam.obs_sigma_theta_rad", 0.005, 0.05, false},
    {"slam.association_gate", 4.0, 30.0, false},
    {"slam.new_landmark_gate", 10.0, 80.0, false},
    {"slam.hit_log_odds", 0.3, 3.0, false},
    {"slam.missed_detection_log_odds", -1.5, -0.1, false},
    {"mapping.min_observations", 1.0, 6.0, true},
    {"mapping.min_group_weight", 0.1, 0.7, false},
    {"mapping.refine_gate_chi2", 6.0, 40.0, false},
    {"mapping.refine_huber", 0.5, 5.0, false},
};

// Splits "group.field"; throws for a name without a dot.
std::pair<std::string, std::string> split(const std::string& name) {
  const auto dot = name.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == name.size())
    throw std::invalid_argument("option '" + name + "': expected group.field");
  return {name.substr(0, dot), name.substr(dot + 1)};
}

}  // namespace

double TunedOption::value_at(double u) const {
  const double v = min + std::clamp(u, 0.0, 1.0) * (max - min);
  return integer ? std::round(v) : v;
}

std::optional<TuneSet> parse_tune_set(std::string_view text) {
  if (text == "detection") return TuneSet::kDetection;
  if (text == "slam") return TuneSet::kSlam;
  if (text == "all") return TuneSet::kAll;
  return std::nullopt;
}

const char* to_string(TuneSet set) {
  switch (set) {
    case TuneSet::kDetection:
      return "detection";
    case TuneSet::kSlam:
      return "slam";
    case TuneSet::kAll:
      return "all";
  }
  return "?";
}

std::vector<TunedOption> tune_space(TuneSet set) {
  std::vector<TunedOption> space;
  if (set != TuneSet::kSlam) space = kDetection;
  if (set != TuneSet::kDetection) space.insert(space.end(), kSlam.begin(), kSlam.end());
  return space;
}

double option_value(const Params& params, const std::string& name) {
  const auto [group, field] = split(name);
  // Through the one JSON mapping of Params (params_json.h), so a name means what it means in a
  // params file; a tune sets a few options per trial, so its cost does not matter.
  const nlohmann::json j = params_to_json(params);
  if (!j.contains(group) || !j[group].contains(field))
    throw std::invalid_argument("option '" + name + "': no such parameter");
  const nlohmann::json& v = j[group][field];
  if (v.is_boolean()) return v.get<bool>() ? 1.0 : 0.0;
  return v.get<double>();
}

Params params_at(const Params& base, const std::vector<TunedOption>& space,
                 const std::vector<double>& x) {
  if (x.size() != space.size()) throw std::invalid_argument("params_at: x has the wrong size");
  nlohmann::json j = params_to_json(base);
  for (size_t i = 0; i < space.size(); ++i) {
    const TunedOption& o = space[i];
    const auto [group, field] = split(o.name);
    if (!j.contains(group) || !j[group].contains(field))
      throw std::invalid_argument("option '" + o.name + "': no such parameter");
    const double v = o.value_at(x[i]);
    if (o.integer)
      j[group][field] = static_cast<long>(v);
    else
      j[group][field] = v;
  }
  std::vector<std::string> errors;
  Params p = params_from_json(j, errors, base);
  if (!errors.empty()) throw std::invalid_argument("params_at: " + errors.front());
  return p;
}

std::vector<double> unit_point(const Params& params, const std::vector<TunedOption>& space) {
  std::vector<double> x;
  x.reserve(space.size());
  for (const TunedOption& o : space) {
    const double v = option_value(params, o.name);
    x.push_back(std::clamp((v - o.min) / (o.max - o.min), 0.0, 1.0));
  }
  return x;
}

}  // namespace parkmap
