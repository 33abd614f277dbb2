#include "core/mapping/size_eval.h"

#include <cmath>

namespace parkmap {

SizeEval evaluate_sizes(const std::vector<MapVehicle>& map, const Truth& truth,
                        const std::vector<std::pair<int, int>>& pairs) {
  SizeEval e;
  double sl = 0.0, sw = 0.0, sv = 0.0;
  for (const auto& [mi, ti] : pairs) {
    const MapVehicle& v = map[static_cast<size_t>(mi)];
    const OrientedBox& t = truth.vehicles[static_cast<size_t>(ti)];
    const bool van = truth_class(truth, static_cast<size_t>(ti)) == VehicleClass::kVan;
    ++e.matched;
    if (v.length_measured) {
      const double d = v.length_m - t.length_m;
      ++e.length_measured;
      sl += d * d;
      if (van) ++e.vans_measured, sv += d * d;
    }
    if (v.width_measured) {
      const double d = v.width_m - t.width_m;
      ++e.width_measured;
      sw += d * d;
    }
    const SizeClass truth_class_of = van ? SizeClass::kVan : SizeClass::kCar;
    const bool correct = v.size_class == truth_class_of;
    e.class_correct += correct ? 1 : 0;
    e.class_unknown += v.size_class == SizeClass::kUnknown ? 1 : 0;
    if (van) {
      ++e.vans;
      e.vans_correct += correct ? 1 : 0;
    }
  }
  if (e.length_measured) e.length_rmse_m = std::sqrt(sl / e.length_measured);
  if (e.width_measured) e.width_rmse_m = std::sqrt(sw / e.width_measured);
  if (e.vans_measured) e.van_length_rmse_m = std::sqrt(sv / e.vans_measured);
  return e;
}

}  // namespace parkmap
