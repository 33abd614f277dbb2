#include "core/mapping/vehicle_size_estimate.h"

#include <cmath>

namespace parkmap {
namespace {

// (mean, std) of one dimension: measured, or the model's with the fleet's spread.
std::pair<double, double> dimension(const SizeSamples& s, double model_m, double unmeasured_std_m,
                                    double floor_std_m) {
  if (s.n == 0) return {model_m, unmeasured_std_m};
  const double var = s.n > 1 ? s.m2 / static_cast<double>(s.n - 1) : 0.0;
  return {s.mean_m, std::sqrt(var / static_cast<double>(s.n) + floor_std_m * floor_std_m)};
}

}  // namespace

const char* to_string(SizeClass c) {
  switch (c) {
    case SizeClass::kCar:
      return "car";
    case SizeClass::kVan:
      return "van";
    case SizeClass::kUnknown:
      return "unknown";
  }
  return "unknown";
}

std::optional<SizeClass> parse_size_class(const std::string& name) {
  if (name == "car") return SizeClass::kCar;
  if (name == "van") return SizeClass::kVan;
  if (name == "unknown") return SizeClass::kUnknown;
  return std::nullopt;
}

VehicleSizeEstimate estimate_vehicle_size(const SizeSamples& length, const SizeSamples& width,
                                          const VehicleModelOptions& model, const VanPrior& van) {
  VehicleSizeEstimate e;
  std::tie(e.length_m, e.length_std_m) =
      dimension(length, model.length_m, kUnmeasuredLengthStd_m, kLengthFloorStd_m);
  std::tie(e.width_m, e.width_std_m) =
      dimension(width, model.width_m, kUnmeasuredWidthStd_m, kWidthFloorStd_m);
  e.length_measured = length.n > 0;
  e.width_measured = width.n > 0;
  if (e.length_measured) {
    e.size_class = e.length_m >= kVanMinMeasuredLength_m ? SizeClass::kVan : SizeClass::kCar;
  } else if (van.min_width_m > 0.0 && e.width_measured && e.width_m >= van.min_width_m) {
    e.size_class = SizeClass::kVan;
    if (van.length_m > 0.0) e.length_m = van.length_m;
  }
  return e;
}

}  // namespace parkmap
