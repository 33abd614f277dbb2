#pragma once
// The one place Params are converted to and from JSON.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/pipeline/params.h"

namespace parkmap {

// Every parameter as {"group": {"field": value}}.
nlohmann::json params_to_json(const Params& params);

// Reads `j` over a copy of `base` (missing keys keep base's values). Problems are appended to
// `errors` by dotted name ("gating.inner_ratio: 3 is out of range [0.1, 1]", "histogram.foo:
// unknown key", "slam.particles: expected an integer, got string"); fields with problems keep
// base's value.
Params params_from_json(const nlohmann::json& j, std::vector<std::string>& errors,
                        const Params& base = Params{});

// Loads a params file; throws InputError naming the file and every problem found.
Params load_params_file(const std::string& path);

// Writes params atomically (temporary file + rename); throws IoError.
void save_params_file(const std::string& path, const Params& params);

// One row per parameter, for documentation and UIs: dotted name, unit, default, range, meaning.
struct ParamInfo {
  std::string name;
  std::string unit;
  std::string type;  // "double", "int" or "bool"
  double min = 0.0, max = 0.0;
  std::string default_value;
  std::string doc;
};
std::vector<ParamInfo> describe_params(const Params& params = Params{});

}  // namespace parkmap
