#pragma once
// The class of a simulated vehicle as truth.json records it ("class": "car" | "van"): a van
// (or SUV) is drawn from a population of long vehicles or is itself long.
#include <optional>
#include <string>

#include "core/sim/layout.h"

namespace parkmap {

enum class VehicleClass { kCar, kVan };

// Length from which a vehicle, or a population's shortest vehicle, counts as a van (metres).
inline constexpr double kVanMinLength_m = 5.3;

// "van" when the population's minimum length or the vehicle's own length is >= kVanMinLength_m,
// else "car". `population` is null for a vehicle placed by hand (only its length decides).
inline VehicleClass classify_vehicle(const CarPopulation* population, double length_m) {
  const bool long_population = population && population->length_min_m >= kVanMinLength_m;
  return long_population || length_m >= kVanMinLength_m ? VehicleClass::kVan : VehicleClass::kCar;
}

inline const char* vehicle_class_name(VehicleClass c) {
  return c == VehicleClass::kVan ? "van" : "car";
}

// The class named `name` ("car" or "van"), nullopt for any other string.
inline std::optional<VehicleClass> parse_vehicle_class(const std::string& name) {
  if (name == "car") return VehicleClass::kCar;
  if (name == "van") return VehicleClass::kVan;
  return std::nullopt;
}

}  // namespace parkmap
