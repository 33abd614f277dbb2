#include "core/sim/ray_caster.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/sim/sim_random.h"

namespace parkmap {
namespace {

Scene one_box(double x, double y, double theta, double length, double width) {
  Scene s;
  SceneCar car;
  car.box = {Pose2(x, y, theta), length, width};
  car.outline = rounded_outline(car.box, 0.0);
  s.cars.push_back(car);
  return s;
}

Eigen::Vector2d dir(double a) { return {std::cos(a), std::sin(a)}; }

TEST(RayCaster, BeamHittingAKnownBoxReturnsTheRange) {
  const RayCaster rc(one_box(10.0, 0.0, 0.0, 4.0, 2.0));
  RayHit h = rc.cast({0, 0}, dir(0.0), 30.0);
  ASSERT_TRUE(h.hit());
  EXPECT_EQ(h.kind, SurfaceKind::kCar);
  EXPECT_EQ(h.index, 0);
  EXPECT_NEAR(h.range_m, 8.0, 1e-12);  // the rear face at x = 8
  EXPECT_NEAR(std::abs(h.normal.x()), 1.0, 1e-12);
  // From below, straight up: the side at y = -1, 4 m away.
  h = rc.cast({10.5, -5.0}, dir(kPi / 2), 30.0);
  ASSERT_TRUE(h.hit());
  EXPECT_NEAR(h.range_m, 4.0, 1e-12);
  // An oblique beam at 5 deg hits the rear face at y = 8 tan 5deg (inside the 2 m face).
  h = rc.cast({0, 0}, dir(deg2rad(5.0)), 30.0);
  ASSERT_TRUE(h.hit());
  EXPECT_NEAR(h.range_m, 8.0 / std::cos(deg2rad(5.0)), 1e-12);
  // A beam passing above the box, away from it, or beyond max range: no echo.
  EXPECT_FALSE(rc.cast({0, 0}, dir(deg2rad(10.0)), 30.0).hit());  // 8 tan 10deg = 1.41 > 1
  EXPECT_FALSE(rc.cast({0, 0}, dir(kPi), 30.0).hit());
  EXPECT_FALSE(rc.cast({0, 0}, dir(0.0), 7.9).hit());
}

TEST(RayCaster, RotatedBoxAndOriginOutsideTheGrid) {
  // Box at 45 deg: its corner (+L/2 along the axis) points at the origin side.
  const RayCaster rc(one_box(20.0, 20.0, kPi / 4, 4.0, 2.0));
  const RayHit h = rc.cast({-100.0, -100.0}, dir(kPi / 4), 500.0);
  ASSERT_TRUE(h.hit());
  // Along the diagonal the first surface is the short face at 2 m before the centre.
  EXPECT_NEAR(h.range_m, std::hypot(120.0, 120.0) - 2.0, 1e-9);
}

TEST(RayCaster, CirclesAndKerbVisibility) {
  Scene s;
  s.circles.push_back({{0.0, 10.0}, 0.5});
  s.kerbs.push_back({{{-5.0, 5.0}, {5.0, 5.0}}});
  const RayCaster rc(s);
  std::vector<uint8_t> kerb_on{1}, kerb_off{0};
  RayHit h = rc.cast({0, 0}, dir(kPi / 2), 30.0, &kerb_on);
  EXPECT_EQ(h.kind, SurfaceKind::kKerb);
  EXPECT_NEAR(h.range_m, 5.0, 1e-12);
  h = rc.cast({0, 0}, dir(kPi / 2), 30.0, &kerb_off);
  EXPECT_EQ(h.kind, SurfaceKind::kCircle);
  EXPECT_NEAR(h.range_m, 9.5, 1e-12);
  EXPECT_NEAR(h.normal.y(), -1.0, 1e-12);
}

// Brute force over every primitive, for comparison with the grid walk.
double brute_force(const Scene& s, const Eigen::Vector2d& o, const Eigen::Vector2d& d,
                   double max_t) {
  double best = std::numeric_limits<double>::infinity();
  auto seg = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d e = b - a, ao = a - o;
    const double den = d.x() * e.y() - d.y() * e.x();
    if (std::abs(den) < 1e-12) return;
    const double t = (ao.x() * e.y() - ao.y() * e.x()) / den;
    const double u = (ao.x() * d.y() - ao.y() * d.x()) / den;
    if (u >= 0 && u <= 1 && t > 1e-9 && t <= max_t) best = std::min(best, t);
  };
  for (const auto& c : s.cars) {
    for (size_t i = 0; i < c.outline.size(); ++i)
      seg(c.outline[i], c.outline[(i + 1) % c.outline.size()]);
  }
  for (const auto& w : s.walls) {
    for (size_t i = 0; i + 1 < w.points.size(); ++i) seg(w.points[i], w.points[i + 1]);
  }
  for (const auto& c : s.circles) {
    const Eigen::Vector2d oc = o - c.centre;
    const double b = d.dot(oc), disc = b * b - (oc.squaredNorm() - c.radius_m * c.radius_m);
    if (disc < 0) continue;
    double t = -b - std::sqrt(disc);
    if (t <= 1e-9) t = -b + std::sqrt(disc);  // origin inside: the far side (as documented)
    if (t > 1e-9 && t <= max_t) best = std::min(best, t);
  }
  return best;
}

TEST(RayCaster, GridWalkAgreesWithBruteForceOnARandomScene) {
  SimRandom rng(42);
  Scene s;
  for (int i = 0; i < 150; ++i) {
    SceneCar car;
    car.box = {Pose2(rng.uniform(-40, 40), rng.uniform(-40, 40), rng.uniform(-kPi, kPi)),
               rng.uniform(3.8, 5.2), rng.uniform(1.6, 2.0)};
    car.outline = rounded_outline(car.box, 0.25);
    s.cars.push_back(car);
  }
  for (int i = 0; i < 20; ++i) {
    s.walls.push_back({{{rng.uniform(-50, 50), rng.uniform(-50, 50)},
                        {rng.uniform(-50, 50), rng.uniform(-50, 50)}}});
    s.circles.push_back({{rng.uniform(-40, 40), rng.uniform(-40, 40)}, rng.uniform(0.1, 0.6)});
  }
  for (double cell : {0.7, 1.5, 4.0}) {
    const RayCaster rc(s, cell);
    int hits = 0;
    for (int k = 0; k < 4000; ++k) {
      const Eigen::Vector2d o(rng.uniform(-60, 60), rng.uniform(-60, 60));
      const Eigen::Vector2d d = dir(rng.uniform(-kPi, kPi));
      const double expect = brute_force(s, o, d, 30.0);
      const RayHit h = rc.cast(o, d, 30.0);
      if (std::isinf(expect)) {
        EXPECT_FALSE(h.hit()) << "ray " << k;
      } else {
        ASSERT_TRUE(h.hit()) << "ray " << k;
        EXPECT_NEAR(h.range_m, expect, 1e-9) << "ray " << k;
        ++hits;
      }
    }
    EXPECT_GT(hits, 1000);  // the comparison exercised real hits
  }
}

}  // namespace
}  // namespace parkmap
