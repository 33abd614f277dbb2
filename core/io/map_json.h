#pragma once
// map.json, format "parkmap.map/1" (DESIGN.md).
#include <nlohmann/json.hpp>
#include <string>

#include "core/mapping/vehicle_map.h"

namespace parkmap {

inline constexpr const char* kMapFormat = "parkmap.map/1";

nlohmann::json map_to_json(const VehicleMap& map);
// Throws InputError (naming `what`, e.g. the file) on a wrong format id or malformed fields.
VehicleMap map_from_json(const nlohmann::json& j, const std::string& what = "map.json");

VehicleMap load_map_file(const std::string& path);
// Atomic write (temporary file + rename).
void save_map_file(const std::string& path, const VehicleMap& map);

}  // namespace parkmap
