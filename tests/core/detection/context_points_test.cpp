#include "core/detection/context_points.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <utility>

namespace parkmap {
namespace {

using Key = std::pair<double, double>;

std::vector<Eigen::Vector2d> random_points(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-30.0, 30.0);
  std::vector<Eigen::Vector2d> out;
  for (int k = 0; k < n; ++k) out.emplace_back(u(rng), u(rng));
  // Points exactly on cell borders and on a line through them.
  for (int k = -5; k <= 5; ++k) out.emplace_back(static_cast<double>(k), 2.0);
  return out;
}

// Every point in `want` is visited, and no point is visited more often than it occurs.
void expect_superset(const std::map<Key, int>& visited, const std::map<Key, int>& want,
                     const std::map<Key, int>& all) {
  for (const auto& [p, n] : want) {
    const auto it = visited.find(p);
    ASSERT_NE(it, visited.end()) << p.first << " " << p.second;
    EXPECT_EQ(it->second, n);
  }
  for (const auto& [p, n] : visited) EXPECT_LE(n, all.at(p));
}

TEST(ContextPoints, NearLineVisitsEveryPointOfTheBandOnce) {
  std::mt19937 rng(7);
  const std::vector<Eigen::Vector2d> points = random_points(4000, rng);
  std::map<Key, int> all;
  for (const auto& p : points) ++all[{p.x(), p.y()}];
  const ContextPoints index(points, 1.0);
  EXPECT_EQ(index.size(), static_cast<int>(points.size()));
  std::uniform_real_distribution<double> u(-35.0, 35.0), angle(-3.2, 3.2);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector2d a(u(rng), u(rng));
    const double th = trial < 4 ? trial * 1.5707963267948966 : angle(rng);
    const Eigen::Vector2d dir(std::cos(th), std::sin(th));
    const Eigen::Vector2d n(-dir.y(), dir.x());
    const double tol = trial % 2 ? 0.15 : 0.6;
    std::map<Key, int> want, visited;
    for (const auto& p : points)
      if (std::abs(n.dot(p - a)) <= tol) ++want[{p.x(), p.y()}];
    int count = 0;
    index.for_each_near_line(a, dir, tol, [&](const Eigen::Vector2d& p) {
      ++visited[{p.x(), p.y()}];
      ++count;
    });
    expect_superset(visited, want, all);
    // A superset of a band a few cells wide, not the whole cloud.
    EXPECT_LT(count, 1000) << trial;
  }
}

TEST(ContextPoints, RectVisitsEveryPointInsideOnce) {
  std::mt19937 rng(11);
  const std::vector<Eigen::Vector2d> points = random_points(4000, rng);
  std::map<Key, int> all;
  for (const auto& p : points) ++all[{p.x(), p.y()}];
  const ContextPoints index(points, 1.0);
  std::uniform_real_distribution<double> u(-35.0, 35.0), size(0.0, 6.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector2d lo(u(rng), u(rng));
    const Eigen::Vector2d hi = lo + Eigen::Vector2d(size(rng), size(rng));
    std::map<Key, int> want, visited;
    for (const auto& p : points)
      if (p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y())
        ++want[{p.x(), p.y()}];
    index.for_each_in_rect(lo, hi, [&](const Eigen::Vector2d& p) { ++visited[{p.x(), p.y()}]; });
    expect_superset(visited, want, all);
  }
}

TEST(ContextPoints, NoPointsVisitsNothing) {
  const ContextPoints index({}, 1.0);
  EXPECT_TRUE(index.empty());
  int n = 0;
  index.for_each_near_line({0.0, 0.0}, {1.0, 0.0}, 1.0, [&](const Eigen::Vector2d&) { ++n; });
  index.for_each_in_rect({-1.0, -1.0}, {1.0, 1.0}, [&](const Eigen::Vector2d&) { ++n; });
  EXPECT_EQ(n, 0);
}

}  // namespace
}  // namespace parkmap
