#include "core/scanmatch/correlative_search.h"

#include <gtest/gtest.h>

#include "core/scanmatch/local_submap.h"
#include "tests/core/scanmatch/scan_world_helpers.h"

namespace parkmap {
namespace {

// Score of one lattice pose, computed directly from the fine grid.
double lattice_score(const DistanceGrid& g, const std::vector<Eigen::Vector2d>& pts,
                     const Pose2& pose, double sigma) {
  double sum = 0.0;
  const Eigen::Vector2d o = g.origin_m();
  for (const Eigen::Vector2d& p : pts) {
    const Eigen::Vector2d q = pose.transform(p) - o;
    const int ix = static_cast<int>(std::floor(q.x() / g.resolution_m()));
    const int iy = static_cast<int>(std::floor(q.y() / g.resolution_m()));
    if (g.value(ix, iy) == DistanceGrid::kFar) continue;
    const double d = g.distance_m(ix, iy);
    sum += std::exp(-d * d / (2.0 * sigma * sigma));
  }
  return sum / static_cast<double>(pts.size());
}

TEST(CorrelativeSearch, BranchAndBoundFindsTheBruteForceOptimum) {
  ScanMatchOptions o;
  o.linear_search_window_m = 0.3;
  o.angular_search_window_rad = 0.05;
  o.angular_search_step_rad = 0.01;
  const test::World w = test::car_park();
  const Pose2 a(2.0, 1.0, 0.4), b = a * Pose2(0.5, -0.2, 0.1);
  LocalSubmap submap(o);
  submap.insert(extract_scan_points(test::cast(w, a), o), a);
  const std::vector<Eigen::Vector2d> pts = extract_scan_points(test::cast(w, b), o).matched;
  for (const Pose2& guess : {b * Pose2(0.2, 0.1, 0.03), b * Pose2(-0.25, 0.2, -0.04)}) {
    const SearchResult r = correlative_search(submap.grid(), pts, guess, o);
    double best = 0.0;
    const double res = o.resolution_m;
    for (int k = -5; k <= 5; ++k)
      for (int dy = -6; dy <= 6; ++dy)
        for (int dx = -6; dx <= 6; ++dx)
          best = std::max(best, lattice_score(submap.grid(), pts,
                                              Pose2(guess.x + dx * res, guess.y + dy * res,
                                                    guess.theta + k * 0.01),
                                              o.kernel_sigma_m));
    // The same optimum (up to the tie-break's 1e-3 and float sums), with far fewer evaluations.
    EXPECT_NEAR(r.score, best, 2e-3);
    EXPECT_NEAR(lattice_score(submap.grid(), pts, r.pose, o.kernel_sigma_m), r.score, 1e-4);
    EXPECT_LT(r.nodes, 11 * 13 * 13);
    EXPECT_LT((r.pose.translation() - b.translation()).norm(), 0.08);
  }
}

TEST(CorrelativeSearch, StaysInsideTheWindow) {
  const ScanMatchOptions o;
  const test::World w = test::room();
  const Pose2 a(0.5, -0.5, 0.3);
  LocalSubmap submap(o);
  submap.insert(extract_scan_points(test::cast(w, a), o), a);
  const Pose2 guess = a * Pose2(1.5, 0.0, 0.3);
  const SearchResult r =
      correlative_search(submap.grid(), extract_scan_points(test::cast(w, a), o).matched, guess, o);
  EXPECT_LE(std::abs(r.pose.x - guess.x), o.linear_search_window_m + 1e-9);
  EXPECT_LE(std::abs(r.pose.y - guess.y), o.linear_search_window_m + 1e-9);
  EXPECT_LE(std::abs(angle_diff(r.pose.theta, guess.theta)), o.angular_search_window_rad + 1e-9);
  EXPECT_GT((r.pose.translation() - a.translation()).norm(), 0.5);
}

TEST(CorrelativeSearch, AFloorBelowTheOptimumFindsItWithLessWorkAndOneAboveFindsNothing) {
  ScanMatchOptions o;
  o.linear_search_window_m = 2.0;  // a loop closure's window, where most of the work is pruned
  o.angular_search_window_rad = 0.35;
  const test::World w = test::car_park();
  const Pose2 a(2.0, 1.0, 0.4), b = a * Pose2(0.5, -0.2, 0.1);
  LocalSubmap submap(o);
  submap.insert(extract_scan_points(test::cast(w, a), o), a);
  const std::vector<Eigen::Vector2d> pts = extract_scan_points(test::cast(w, b), o).matched;
  const Pose2 guess = b * Pose2(0.2, 0.1, 0.03);
  const SearchResult all = correlative_search(submap.grid(), pts, guess, o);
  ASSERT_GT(all.score, 0.5);
  o.search_floor_score = all.score - 0.05;
  const SearchResult floored = correlative_search(submap.grid(), pts, guess, o);
  EXPECT_EQ(floored.score, all.score);
  EXPECT_EQ(floored.pose.x, all.pose.x);
  EXPECT_EQ(floored.pose.theta, all.pose.theta);
  EXPECT_LT(floored.nodes, all.nodes);
  // Nothing scores above a floor over the optimum: score 0 at the guess.
  o.search_floor_score = all.score + 0.01;
  const SearchResult none = correlative_search(submap.grid(), pts, guess, o);
  EXPECT_EQ(none.score, 0.0);
  EXPECT_DOUBLE_EQ(none.pose.x, guess.x);
}

TEST(CorrelativeSearch, FirstAboveTheFloorAwayAgreesWithTheBestOnWhetherOneExists) {
  // A row of cars every 2.5 m: an alternative a bay away scores nearly as well as the match.
  ScanMatchOptions o;
  o.linear_search_window_m = 4.0;
  o.angular_search_window_rad = 0.1;
  const test::World w = test::car_park();
  const Pose2 a(2.0, 1.0, 0.0), b = a * Pose2(0.3, 0.0, 0.0);
  LocalSubmap submap(o);
  submap.insert(extract_scan_points(test::cast(w, a), o), a);
  const std::vector<Eigen::Vector2d> pts = extract_scan_points(test::cast(w, b), o).matched;
  const SearchResult match = correlative_search(submap.grid(), pts, b, o);
  ASSERT_GT(match.score, 0.5);
  const SearchResult best =
      correlative_search_away(submap.grid(), pts, match.pose, o, match.pose.translation(), 1.0);
  ASSERT_GT(best.score, 0.0);
  int found = 0;
  // Floors below and above the best alternative: the first pose found above a floor is above
  // it and at least 1 m away, with less work than the best; above the best, none is found.
  for (const double floor : {0.5 * best.score, 0.9 * best.score, best.score + 0.01}) {
    o.search_floor_score = floor;
    const SearchResult full =
        correlative_search_away(submap.grid(), pts, match.pose, o, match.pose.translation(), 1.0);
    const SearchResult first = correlative_search_away(submap.grid(), pts, match.pose, o,
                                                       match.pose.translation(), 1.0, true);
    EXPECT_EQ(first.score > 0.0, full.score > 0.0) << floor;
    if (full.score > 0.0) {
      ++found;
      EXPECT_GT(first.score, floor);
      EXPECT_LE(first.score, full.score);
      EXPECT_GE((first.pose.translation() - match.pose.translation()).norm(), 1.0);
      EXPECT_LE(first.nodes, full.nodes);
    } else {
      EXPECT_EQ(first.score, 0.0);
    }
  }
  EXPECT_EQ(found, 2);
}

TEST(CorrelativeSearch, NothingToSearchGivesTheGuess) {
  const ScanMatchOptions o;
  const LocalSubmap submap(o);
  const Pose2 g(1.0, 2.0, 0.5);
  const SearchResult r = correlative_search(submap.grid(), {{1.0, 0.0}}, g, o);
  EXPECT_EQ(r.score, 0.0);
  EXPECT_DOUBLE_EQ(r.pose.x, g.x);
}

}  // namespace
}  // namespace parkmap
