// Simulator speed: scans of 361 beams (0.5 deg) in a car park of about 200 cars, the size the
// performance issue asks for (>= 20,000 scans and 200 vehicles).
#include <benchmark/benchmark.h>

#include "core/sim/presets.h"
#include "core/sim/simulator.h"

namespace parkmap {
namespace {

// A large garage: 8 rows of 30 perpendicular bays (4 double rows), 85 % occupied, pillars on
// each spine, a loop through the first and third aisles.
Layout big_garage() {
  Layout l = preset_layout("garage");
  l.name = "big-garage";
  l.rows.clear();
  l.pillars.clear();
  l.walls = {{{{-9, -4}, {84, -4}, {84, 74}, {-9, 74}, {-9, -4}}}};
  for (int d = 0; d < 4; ++d) {
    const double y = 5.5 + d * 18.0;
    for (int side : {-1, +1}) {
      ParkingRow r = ParkingRow::of_style(BayStyle::kPerpendicular);
      r.start = {0.0, y};
      r.bays = 30;
      r.side = side;
      r.occupancy = 0.85;
      l.rows.push_back(r);
    }
    for (double x = 0.0; x <= 75.0; x += 7.5) l.pillars.push_back({{x, y}, 0.4, false});
  }
  l.path.waypoints = {
      {{-4.0, 14.5}, 2.5}, {{79.0, 14.5}, 2.5}, {{79.0, 50.5}, 2.5}, {{-4.0, 50.5}, 2.5}};
  l.path.loop = true;
  return l;
}

void BM_SimulateScan361Beams200Cars(benchmark::State& state) {
  SimOptions o;
  o.resolution_deg = 0.5;
  o.scans = 1'000'000;
  Simulator sim(big_garage(), o, 1);
  state.counters["vehicles"] = static_cast<double>(sim.scene().cars.size());
  for (auto _ : state) {
    auto s = sim.next();
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SimulateScan361Beams200Cars)->Unit(benchmark::kMicrosecond);

void BM_Simulate20000Scans361Beams200Cars(benchmark::State& state) {
  SimOptions o;
  o.resolution_deg = 0.5;
  o.scans = 20'000;
  for (auto _ : state) {
    int64_t valid = 0;
    const Truth t = simulate_stream(big_garage(), o, 1, [&](const SimulatedScan& s) {
      for (auto v : s.record.scan.valid) valid += v;
    });
    benchmark::DoNotOptimize(valid);
    state.counters["vehicles"] = static_cast<double>(t.vehicles.size());
  }
}
BENCHMARK(BM_Simulate20000Scans361Beams200Cars)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace parkmap
