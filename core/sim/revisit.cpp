#include "core/sim/revisit.h"

#include <cmath>
#include <sstream>

#include "core/io/diagnostic.h"
#include "core/sim/sim_random.h"

namespace parkmap {
namespace {

// truth.json keeps 0.1 mm and 1 urad; a frame that differs by more is another frame (a
// different scanner timing shifts the first scan's pose by millimetres along the drive).
constexpr double kSameBay_m = 1e-3;
constexpr double kSameBay_rad = 1e-4;

void check_bays(const Scene& base, const Pose2& world_in_layout, const Truth& first,
                const std::string& what) {
  if (first.bays.empty()) {
    throw InputError(what +
                     ": no \"bays\" (a revisit needs the first visit's bays: simulate "
                     "it again with this version)");
  }
  if (first.bays.size() != base.bays.size()) {
    throw InputError(what + ": " + std::to_string(first.bays.size()) + " bays, the layout has " +
                     std::to_string(base.bays.size()) + " (another layout?)");
  }
  for (size_t k = 0; k < base.bays.size(); ++k) {
    const TruthBay& b = first.bays[k];
    const Pose2 in_layout = world_in_layout * b.box.pose;
    const SceneBay& want = base.bays[k];
    const double off_m = (in_layout.translation() - want.box.pose.translation()).norm();
    const double off_rad = std::abs(normalize_axis(in_layout.theta - want.box.pose.theta));
    if (b.row != want.row || b.index != want.index || off_m > kSameBay_m ||
        off_rad > kSameBay_rad) {
      std::ostringstream msg;
      msg << what << ": bays[" << k << "] (row " << b.row << " bay " << b.index << ") is " << off_m
          << " m and " << off_rad
          << " rad from the layout's bay in this simulation's frame: not the same layout, "
             "drive and scanner timing as the first visit";
      throw InputError(msg.str());
    }
  }
}

}  // namespace

RevisitScene make_revisit(const Layout& layout, const Pose2& world_in_layout, const Truth& first,
                          const RevisitOptions& options, const std::string& what) {
  if (!(options.churn >= 0.0 && options.churn <= 1.0)) {
    throw InputError("churn: expected a probability from 0 to 1");
  }
  RevisitScene out;
  // The static structure and the bays; the cars are the first visit's, not this seed's.
  out.scene = build_scene(layout, 0);
  out.scene.cars.clear();
  for (auto& bay : out.scene.bays) bay.car = -1;
  check_bays(out.scene, world_in_layout, first, what);

  // Separate streams for leaving, filling and the new cars: a car's fate does not depend on
  // how many draws the new cars took.
  SimRandom leave = SimRandom::stream(options.churn_seed, 10);
  SimRandom fill = SimRandom::stream(options.churn_seed, 11);
  SimRandom cars = SimRandom::stream(options.churn_seed, 12);
  std::vector<int> bay_of(first.vehicles.size(), -1);
  for (size_t k = 0; k < first.bays.size(); ++k) {
    const int v = first.bays[k].vehicle;
    if (v >= 0 && static_cast<size_t>(v) < bay_of.size()) bay_of[static_cast<size_t>(v)] = k;
  }
  for (size_t i = 0; i < first.vehicles.size(); ++i) {
    if (leave.uniform() < options.churn) {
      out.record.left.push_back(static_cast<int>(i));
      continue;
    }
    const int bay = bay_of[i];
    const CarPopulation& pop =
        bay >= 0 ? row_population(layout, first.bays[static_cast<size_t>(bay)].row) : layout.cars;
    SceneCar car;
    car.box = first.vehicles[i];
    car.box.pose = world_in_layout * first.vehicles[i].pose;
    car.box.pose.theta = normalize_axis(car.box.pose.theta);
    car.dark = i < first.dark.size() && first.dark[i];
    car.vehicle_class = truth_class(first, i);
    car.outline = rounded_outline(car.box, pop.corner_radius_m);
    const int index = static_cast<int>(out.scene.cars.size());
    if (bay >= 0) out.scene.bays[static_cast<size_t>(bay)].car = index;
    out.record.stayed.emplace_back(static_cast<int>(i), index);
    out.scene.cars.push_back(std::move(car));
  }
  for (size_t k = 0; k < first.bays.size(); ++k) {
    if (first.bays[k].vehicle >= 0) continue;
    if (!(fill.uniform() < options.churn)) continue;
    SceneBay& bay = out.scene.bays[k];
    if (auto car = park_in_bay(layout, bay.row, bay.index, cars, out.scene.cars)) {
      bay.car = static_cast<int>(out.scene.cars.size());
      out.record.arrived.push_back(bay.car);
      out.scene.cars.push_back(std::move(*car));
    }
  }
  out.record.churn = options.churn;
  out.record.churn_seed = options.churn_seed;
  return out;
}

}  // namespace parkmap
