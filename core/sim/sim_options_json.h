#pragma once
// SimOptions <-> JSON ({"resolution_deg": 0.5, ...}), walking SimOptions::visit().
#include <nlohmann/json.hpp>
#include <string>

#include "core/sim/sim_options.h"

namespace parkmap {

nlohmann::json sim_options_to_json(const SimOptions& options);
// Reads over a copy of `base`. Throws InputError naming `what` and the key on unknown keys,
// wrong types and values outside the field's FieldSpec range.
SimOptions sim_options_from_json(const nlohmann::json& j, const std::string& what,
                                 const SimOptions& base = SimOptions{});
// Throws IoError when unreadable, InputError when malformed.
SimOptions load_sim_options_file(const std::string& path, const SimOptions& base = SimOptions{});

}  // namespace parkmap
