#pragma once
// A map vehicle's own size and class (issue 19 part 2, beyond the paper's one model size): the
// lengths and widths the detector measured in the views that showed both ends (both long sides)
// of the vehicle, averaged per landmark (vehicle_size.h), with a prior where none was measured.
#include <optional>
#include <string>

#include "core/detection/vehicle_model_options.h"

namespace parkmap {

// "car", "van" (or SUV: a long vehicle) and "unknown" (no length measured: a vehicle seen from
// one end or one side only).
enum class SizeClass { kUnknown, kCar, kVan };
const char* to_string(SizeClass c);
std::optional<SizeClass> parse_size_class(const std::string& name);

// Running mean and sum of squared deviations (Welford) of one dimension's measurements.
struct SizeSamples {
  double mean_m = 0.0;
  double m2 = 0.0;  // sum of squared deviations from the mean, m^2
  int n = 0;
  void add(double x_m) {
    const double d = x_m - mean_m;
    mean_m += d / static_cast<double>(++n);
    m2 += d * (x_m - mean_m);
  }
};

struct VehicleSizeEstimate {
  double length_m = 0.0, width_m = 0.0;
  double length_std_m = 0.0, width_std_m = 0.0;  // of the estimate, not of the fleet
  bool length_measured = false, width_measured = false;
  SizeClass size_class = SizeClass::kUnknown;
};

// The std of a measured dimension is that of the mean of its n samples (their spread over
// sqrt(n); none with one sample) with a floor: the error the views' measurements make, measured
// against the simulator's truth (`parkmap eval`'s size line: length RMSE 0.44-0.47 m on the
// garage and herringbone-vans presets, width 0.09-0.12 m; an end taken for the vehicle's that is
// not one, or a far end seen short). An unmeasured one is the model's (vehicle.length_m,
// width_m) with the spread of the fleet it stands for (kUnmeasured*Std_m). Class: a measured
// length of at least kVanMinMeasuredLength_m is a van, a shorter one a car; without a length,
// unknown. That is the simulator's van threshold (5.3 m, vehicle_class.h) less the measured
// lengths' bias: they come out about 0.2 m short (the true end lies in the unseen gap beyond
// the last return). Calibrated on the map vehicles of all 7 presets x seeds 1-3 (mean bias cars
// -0.13 m, vans -0.21 m): from 5.1 m, 1 of 265 measured cars is a van and 2 of 28 measured vans
// are cars (at 5.3 m: 0 and 6).
inline constexpr double kVanMinMeasuredLength_m = 5.1;
inline constexpr double kLengthFloorStd_m = 0.45;
inline constexpr double kWidthFloorStd_m = 0.1;
inline constexpr double kUnmeasuredLengthStd_m = 0.6;  // cars 3.5-5.2 m, vans to 6.5 m
inline constexpr double kUnmeasuredWidthStd_m = 0.2;   // 1.6-2.3 m

// Where no length was measured, a measured width of at least min_width_m still says van (the
// detector's gating.van_min_width_m: no simulated car measured that wide), and its length is
// then length_m (gating.van_length_m) with the unmeasured spread. 0: off.
struct VanPrior {
  double min_width_m = 0.0;
  double length_m = 0.0;
};

VehicleSizeEstimate estimate_vehicle_size(const SizeSamples& length, const SizeSamples& width,
                                          const VehicleModelOptions& model,
                                          const VanPrior& van = {});

}  // namespace parkmap
