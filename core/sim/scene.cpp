#include "core/sim/scene.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/sim/sim_random.h"

namespace parkmap {
namespace {

constexpr double kClearance_m = 0.2;           // minimum free space between two parked cars
constexpr double kObstacleClearance_m = 0.05;  // ... and between a car and a pillar or tree

// Car size: length from a normal centred in the population's range (2 sigma at its ends,
// clamped), width growing with length (bigger cars are wider) plus a little independent spread.
void draw_size(const CarPopulation& pop, SimRandom& rng, double& length_m, double& width_m) {
  const double lmid = 0.5 * (pop.length_min_m + pop.length_max_m);
  const double lspan = pop.length_max_m - pop.length_min_m;
  length_m = std::clamp(rng.normal(lmid, 0.25 * lspan), pop.length_min_m, pop.length_max_m);
  const double frac = lspan > 0.0 ? (length_m - pop.length_min_m) / lspan : 0.5;
  const double wspan = pop.width_max_m - pop.width_min_m;
  width_m = std::clamp(pop.width_min_m + frac * wspan + rng.normal(0.0, 0.15 * wspan),
                       pop.width_min_m, pop.width_max_m);
}

// Whether `box` comes closer than kClearance_m to a car, or kObstacleClearance_m to an
// obstacle (pillars and trees, as their bounding squares).
bool overlaps_any(const OrientedBox& box, const std::vector<SceneCar>& cars,
                  const std::vector<OrientedBox>& obstacles) {
  const OrientedBox grown{box.pose, box.length_m + kClearance_m, box.width_m + kClearance_m};
  const double reach = 0.5 * std::hypot(grown.length_m, grown.width_m);
  auto hits = [&](const Polygon& p, const OrientedBox& other) {
    const double r = reach + 0.5 * std::hypot(other.length_m, other.width_m);
    if ((other.pose.translation() - box.pose.translation()).squaredNorm() > r * r) return false;
    return area(convex_intersection(p, other.polygon())) > 1e-9;
  };
  const OrientedBox near{box.pose, box.length_m + 2 * kObstacleClearance_m,
                         box.width_m + 2 * kObstacleClearance_m};
  const Polygon grown_poly = grown.polygon(), poly = near.polygon();
  for (const auto& c : cars) {
    if (hits(grown_poly, c.box)) return true;
  }
  for (const auto& o : obstacles) {
    if (hits(poly, o)) return true;
  }
  return false;
}

SceneCar make_car(const OrientedBox& box, bool dark, double corner_radius_m,
                  VehicleClass vehicle_class) {
  SceneCar car;
  car.box = box;
  car.box.pose.theta = normalize_axis(box.pose.theta);
  car.dark = dark;
  car.vehicle_class = vehicle_class;
  car.outline = rounded_outline(car.box, corner_radius_m);
  return car;
}

// One bay's random draws, made for every bay occupied or not so that one bay's randomness does
// not depend on its neighbours' occupancy.
struct BayDraw {
  double length_m = 0.0, width_m = 0.0;
  bool dark = false;
  double along = 0.0, across = 0.0, turn = 0.0;
};

BayDraw draw_bay(const CarPopulation& pop, SimRandom& rng) {
  BayDraw d;
  draw_size(pop, rng, d.length_m, d.width_m);
  d.dark = rng.uniform() < pop.dark_fraction;
  d.along = rng.normal(0.0, pop.position_jitter_m);
  d.across = rng.normal(0.0, pop.position_jitter_m);
  d.turn = rng.normal(0.0, pop.angle_jitter_rad);
  return d;
}

// The box of a car of the given size in bay i of `row`, offset ds along and dn away from the
// reference line, turned by dtheta (layout.h: reference line, side, angle, pitch, gap).
OrientedBox box_in_bay(const ParkingRow& row, int i, double length_m, double width_m, double ds,
                       double dn, double dtheta) {
  const Eigen::Vector2d u(std::cos(row.heading_rad), std::sin(row.heading_rad));
  const Eigen::Vector2d n(-u.y(), u.x());
  const double side = row.side >= 0 ? 1.0 : -1.0;
  const double sa = std::abs(std::sin(row.car_angle_rad)),
               ca = std::abs(std::cos(row.car_angle_rad));
  // Half extent of the car across the reference line, so its nearest corner keeps the gap.
  const double half_across = 0.5 * length_m * sa + 0.5 * width_m * ca;
  const Eigen::Vector2d c = row.start + ((i + 0.5) * row.pitch_m + ds) * u +
                            side * (row.back_gap_m + half_across + dn) * n;
  return OrientedBox{Pose2(c.x(), c.y(), row.heading_rad + side * row.car_angle_rad + dtheta),
                     length_m, width_m};
}

std::optional<SceneCar> fit_car(const ParkingRow& row, int i, const CarPopulation& pop,
                                const BayDraw& d, const std::vector<SceneCar>& cars,
                                const std::vector<OrientedBox>& obstacles) {
  OrientedBox box = box_in_bay(row, i, d.length_m, d.width_m, d.along,
                               std::max(d.across, -0.5 * row.back_gap_m), d.turn);
  if (overlaps_any(box, cars, obstacles)) {
    box = box_in_bay(row, i, d.length_m, d.width_m, 0.0, 0.0, 0.0);  // a careful driver
  }
  if (overlaps_any(box, cars, obstacles)) return std::nullopt;  // the bay is too small
  return make_car(box, d.dark, pop.corner_radius_m, classify_vehicle(&pop, d.length_m));
}

// The cars of one row, and its bays (the car's index in `cars` when occupied).
void place_row(const Layout& layout, int r, SimRandom& rng,
               const std::vector<OrientedBox>& obstacles, Scene& scene) {
  const ParkingRow& row = layout.rows[static_cast<size_t>(r)];
  const CarPopulation& pop = row_population(layout, r);
  for (int i = 0; i < row.bays; ++i) {
    SceneBay bay{bay_box(layout, r, i), r, i, -1};
    const bool occupied = rng.uniform() < row.occupancy;
    const BayDraw d = draw_bay(pop, rng);
    if (occupied) {
      if (auto car = fit_car(row, i, pop, d, scene.cars, obstacles)) {
        bay.car = static_cast<int>(scene.cars.size());
        scene.cars.push_back(std::move(*car));
      }
    }
    scene.bays.push_back(bay);
  }
}

Polyline square(const Eigen::Vector2d& c, double size_m) {
  const double h = 0.5 * size_m;
  return {{c + Eigen::Vector2d(h, -h), c + Eigen::Vector2d(h, h), c + Eigen::Vector2d(-h, h),
           c + Eigen::Vector2d(-h, -h), c + Eigen::Vector2d(h, -h)}};
}

}  // namespace

const CarPopulation& row_population(const Layout& layout, int r) {
  const ParkingRow& row = layout.rows.at(static_cast<size_t>(r));
  return row.cars ? *row.cars : layout.cars;
}

OrientedBox bay_box(const Layout& layout, int r, int i) {
  const ParkingRow& row = layout.rows.at(static_cast<size_t>(r));
  const CarPopulation& pop = row_population(layout, r);
  const double sa = std::abs(std::sin(row.car_angle_rad));
  const double mean_length_m = 0.5 * (pop.length_min_m + pop.length_max_m);
  const double mean_width_m = 0.5 * (pop.width_min_m + pop.width_max_m);
  OrientedBox box = box_in_bay(row, i, mean_length_m, mean_width_m, 0.0, 0.0, 0.0);
  box.pose.theta = normalize_axis(box.pose.theta);
  // Across the car axis neighbouring bays are pitch * sin(angle) apart; a parallel bay (sin
  // near 0) is a pitch long and as wide as the widest car.
  if (sa > 0.5) {
    box.length_m = pop.length_max_m;
    box.width_m = row.pitch_m * sa;
  } else {
    box.length_m = row.pitch_m;
    box.width_m = pop.width_max_m;
  }
  return box;
}

std::vector<OrientedBox> obstacle_boxes(const Layout& layout) {
  std::vector<OrientedBox> obstacles;
  for (const auto& p : layout.pillars)
    obstacles.push_back({Pose2(p.centre.x(), p.centre.y(), 0.0), p.size_m, p.size_m});
  for (const auto& t : layout.trees) {
    obstacles.push_back(
        {Pose2(t.centre.x(), t.centre.y(), 0.0), 2.0 * t.radius_m, 2.0 * t.radius_m});
  }
  return obstacles;
}

std::optional<SceneCar> park_in_bay(const Layout& layout, int r, int i, SimRandom& rng,
                                    const std::vector<SceneCar>& cars) {
  const CarPopulation& pop = row_population(layout, r);
  const BayDraw d = draw_bay(pop, rng);
  return fit_car(layout.rows.at(static_cast<size_t>(r)), i, pop, d, cars, obstacle_boxes(layout));
}

Polygon rounded_outline(const OrientedBox& box, double corner_radius_m, int arc_points) {
  const double hl = 0.5 * box.length_m, hw = 0.5 * box.width_m;
  const double r = std::clamp(corner_radius_m, 0.0, 0.9 * std::min(hl, hw));
  Polygon out;
  // Corners in counter-clockwise order starting at (+hl, -hw), as OrientedBox::corners().
  const double sx[4] = {1, 1, -1, -1}, sy[4] = {-1, 1, 1, -1};
  for (int k = 0; k < 4; ++k) {
    if (r <= 0.0 || arc_points < 2) {
      out.push_back(box.pose.transform({sx[k] * hl, sy[k] * hw}));
      continue;
    }
    const Eigen::Vector2d centre(sx[k] * (hl - r), sy[k] * (hw - r));
    const double a0 = -kPi / 2.0 + k * kPi / 2.0;
    for (int j = 0; j < arc_points; ++j) {
      const double a = a0 + (kPi / 2.0) * j / (arc_points - 1);
      out.push_back(box.pose.transform(centre + r * Eigen::Vector2d(std::cos(a), std::sin(a))));
    }
  }
  return out;
}

Scene build_scene(const Layout& layout, uint64_t seed) {
  Scene scene;
  SimRandom rng = SimRandom::stream(seed, 1);
  for (const auto& v : layout.vehicles) {
    scene.cars.push_back(make_car(v.box, v.dark, layout.cars.corner_radius_m,
                                  classify_vehicle(nullptr, v.box.length_m)));
  }
  const std::vector<OrientedBox> obstacles = obstacle_boxes(layout);
  for (int r = 0; r < static_cast<int>(layout.rows.size()); ++r) {
    const ParkingRow& row = layout.rows[static_cast<size_t>(r)];
    place_row(layout, r, rng, obstacles, scene);
    if (row.kerb) {
      const Eigen::Vector2d u(std::cos(row.heading_rad), std::sin(row.heading_rad));
      scene.kerbs.push_back({{row.start, row.start + row.length_m() * u}});
    }
  }
  scene.walls = layout.walls;
  for (const auto& p : layout.pillars) {
    if (p.round) {
      scene.circles.push_back({p.centre, 0.5 * p.size_m});
    } else {
      scene.walls.push_back(square(p.centre, p.size_m));
    }
  }
  for (const auto& t : layout.trees) scene.circles.push_back({t.centre, t.radius_m});
  scene.kerbs.insert(scene.kerbs.end(), layout.kerbs.begin(), layout.kerbs.end());
  return scene;
}

Scene in_frame(const Scene& scene, const Pose2& frame) {
  const Pose2 inv = frame.inverse();
  auto map_line = [&](const Polyline& l) {
    Polyline out;
    for (const auto& p : l.points) out.points.push_back(inv.transform(p));
    return out;
  };
  Scene out;
  for (const auto& c : scene.cars) {
    SceneCar m = c;
    m.box.pose = inv * c.box.pose;
    m.box.pose.theta = normalize_axis(m.box.pose.theta);
    for (auto& p : m.outline) p = inv.transform(p);
    out.cars.push_back(std::move(m));
  }
  for (const auto& w : scene.walls) out.walls.push_back(map_line(w));
  for (const auto& k : scene.kerbs) out.kerbs.push_back(map_line(k));
  for (const auto& c : scene.circles) out.circles.push_back({inv.transform(c.centre), c.radius_m});
  for (const auto& b : scene.bays) {
    SceneBay m = b;
    m.box.pose = inv * b.box.pose;
    m.box.pose.theta = normalize_axis(m.box.pose.theta);
    out.bays.push_back(m);
  }
  return out;
}

}  // namespace parkmap
