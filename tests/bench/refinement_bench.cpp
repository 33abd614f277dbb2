// The final least-squares refinement of the map and path (core/mapping/map_refinement.h) as the
// map and the log grow: a rectangular loop with cars on both sides of every edge (2.5 m apart,
// as in a car park's rows), driven `laps` times, one update step per 0.5 m (what FastSLAM's
// update_every_m records), vehicles observed within 8 m. The initial guess is what FastSLAM
// hands over: the path off the truth by a slowly varying 0.2 m, the cars by 0.1-0.2 m. Odometry
// with a 0.002 rad/m heading bias. CPU time of one refine_map (the default options).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/geometry/angle.h"
#include "core/mapping/map_refinement.h"
#include "core/pipeline/params.h"

namespace parkmap {
namespace {

struct RefinementWorld {
  RefinementSteps steps;
  std::vector<Pose2> poses, cars;
};

RefinementWorld make_world(int vehicles, int laps) {
  RefinementWorld w;
  // Perimeter for `vehicles` cars, 0.8 per metre (both sides, 2.5 m apart); a 2:1 rectangle.
  const double perimeter = vehicles / 0.8, width = perimeter / 3.0, height = perimeter / 6.0;
  std::mt19937 rng(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<Pose2> truth_cars;
  auto edge = [&](double x0, double y0, double heading, double length) {
    for (double s = 1.25; s < length && static_cast<int>(truth_cars.size()) < vehicles; s += 2.5) {
      for (const double side : {-4.0, 4.0}) {
        const double c = std::cos(heading), sn = std::sin(heading);
        truth_cars.push_back(
            {x0 + s * c - side * sn, y0 + s * sn + side * c, normalize_axis(heading + kPi / 2)});
      }
    }
  };
  edge(0, 0, 0, width);
  edge(width, 0, kPi / 2, height);
  edge(width, height, kPi, width);
  edge(0, height, -kPi / 2, height);
  truth_cars.resize(std::min(truth_cars.size(), static_cast<size_t>(vehicles)));
  // The path: 0.5 m steps around the rectangle.
  std::vector<Pose2> truth;
  for (int lap = 0; lap < laps; ++lap) {
    for (double s = 0; s < width; s += 0.5) truth.push_back({s, 0, 0});
    for (double s = 0; s < height; s += 0.5) truth.push_back({width, s, kPi / 2});
    for (double s = 0; s < width; s += 0.5) truth.push_back({width - s, height, kPi});
    for (double s = 0; s < height; s += 0.5) truth.push_back({0, height - s, -kPi / 2});
  }
  const Pose2 sensor_in_robot(0.5, 0.0, 0.0);
  Pose2 odometry = truth[0];
  for (size_t i = 0; i < truth.size(); ++i) {
    RefinementStep s;
    s.scan = static_cast<int64_t>(7 * i);
    if (i > 0) {
      Pose2 d = truth[i - 1].between(truth[i]);
      d.theta += 0.002 * std::hypot(d.x, d.y);
      odometry = odometry * d;
    }
    s.odometry = odometry;
    s.linked = i > 0;
    s.sensor_in_robot = sensor_in_robot;
    const Pose2 sensor = truth[i] * sensor_in_robot;
    for (const Pose2& car : truth_cars) {
      if ((car.translation() - sensor.translation()).squaredNorm() > 64.0) continue;
      const Pose2 local = sensor.between(car);
      RefinementObservation ob;
      ob.z = {local.x + 0.1 * n01(rng), local.y + 0.1 * n01(rng),
              normalize_axis(local.theta + 0.01 * n01(rng))};
      ob.noise = Eigen::Vector3d(0.1 * 0.1, 0.1 * 0.1, 0.01 * 0.01).asDiagonal();
      s.observations.push_back(ob);
    }
    w.steps.push_back(std::make_shared<const RefinementStep>(std::move(s)));
    const double a = 2.0 * kPi * static_cast<double>(i) / static_cast<double>(truth.size());
    w.poses.push_back(truth[i] *
                      Pose2(0.2 * std::sin(a), 0.2 * (std::cos(a) - 1.0), 0.004 * std::sin(a)));
  }
  for (const Pose2& car : truth_cars)
    w.cars.push_back({car.x + 0.15 * n01(rng), car.y + 0.15 * n01(rng), car.theta});
  return w;
}

void BM_RefineMap(benchmark::State& state) {
  const RefinementWorld w =
      make_world(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const Params params;
  MapRefinement r;
  for (auto _ : state) {
    r = refine_map(w.steps, w.poses, w.cars, params.slam, params.mapping);
    benchmark::DoNotOptimize(r);
  }
  state.counters["vehicles"] = static_cast<double>(w.cars.size());
  state.counters["steps"] = r.steps;
  state.counters["observations"] = r.observations;
  state.counters["associated"] = r.associated;
  state.counters["iterations"] = r.iterations;
}
BENCHMARK(BM_RefineMap)
    ->ArgNames({"vehicles", "laps"})
    ->ArgsProduct({{50, 150, 300, 600}, {1, 4}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace parkmap
