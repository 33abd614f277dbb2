// CMA-ES through cmaes_maximise on functions with known maxima.
#include "app/tune/cmaes_search.h"

#include <gtest/gtest.h>

#include <cmath>

namespace parkmap {
namespace {

double neg_sphere(const std::vector<double>& x, double centre) {
  double s = 0.0;
  for (double v : x) s += (v - centre) * (v - centre);
  return -s;
}

// Rosenbrock's valley, scaled into the cube: maximum 0 at (0.6, 0.6, ...).
double neg_rosenbrock(const std::vector<double>& x) {
  double s = 0.0;
  for (size_t i = 0; i + 1 < x.size(); ++i) {
    const double a = 5.0 * (x[i] - 0.6) + 1.0, b = 5.0 * (x[i + 1] - 0.6) + 1.0;
    s += 100.0 * (b - a * a) * (b - a * a) + (1.0 - a) * (1.0 - a);
  }
  return -s;
}

TEST(CmaesSearch, FindsTheSphereCentreFromACorner) {
  CmaesOptions o;
  o.budget = 400;
  const SearchResult r =
      cmaes_maximise([](const auto& x) { return neg_sphere(x, 0.3); }, std::vector(6, 0.9), o);
  ASSERT_EQ(r.trials.size(), 400u);
  const SearchTrial& best = r.trials[r.best];
  for (double v : best.x) EXPECT_NEAR(v, 0.3, 0.03);
  EXPECT_FALSE(r.stopped);
}

TEST(CmaesSearch, FollowsRosenbrocksValley) {
  CmaesOptions o;
  o.budget = 1500;
  const SearchResult r = cmaes_maximise(neg_rosenbrock, std::vector(4, 0.2), o);
  EXPECT_GT(r.trials[r.best].value, -0.05);
  EXPECT_GT(r.trials[r.best].value, r.trials[0].value + 10.0);
}

// The start comes first as given, every trial stays in the cube, the best is the highest, and
// a seed gives the same search.
TEST(CmaesSearch, StartsAtTheStartStaysInTheCubeAndRepeats) {
  CmaesOptions o;
  o.budget = 60;
  o.sigma0 = 0.5;  // large steps: many proposals would leave the cube
  const std::vector<double> start = {0.1, 0.95, 0.5};
  const auto f = [](const std::vector<double>& x) { return neg_sphere(x, 1.0); };
  const SearchResult a = cmaes_maximise(f, start, o), b = cmaes_maximise(f, start, o);
  ASSERT_EQ(a.trials.size(), 60u);
  EXPECT_EQ(a.trials[0].x, start);
  EXPECT_EQ(a.trials[0].generation, 0);
  EXPECT_EQ(a.trials[1].generation, 1);
  double best = -1e9;
  for (size_t i = 0; i < a.trials.size(); ++i) {
    EXPECT_EQ(a.trials[i].index, static_cast<int>(i));
    for (double v : a.trials[i].x) {
      EXPECT_GE(v, 0.0);
      EXPECT_LE(v, 1.0);
    }
    best = std::max(best, a.trials[i].value);
    EXPECT_EQ(a.trials[i].x, b.trials[i].x);
  }
  EXPECT_EQ(a.trials[a.best].value, best);
  o.seed = 2;
  EXPECT_NE(cmaes_maximise(f, start, o).trials[5].x, a.trials[5].x);
}

TEST(CmaesSearch, StopKeepsWhatWasEvaluatedAndTheBudgetHolds) {
  int calls = 0;
  CmaesOptions o;
  o.budget = 1000;
  const SearchResult r = cmaes_maximise(
      [&](const auto& x) {
        ++calls;
        return neg_sphere(x, 0.5);
      },
      std::vector(3, 0.0), o, {}, [&] { return calls >= 23; });
  EXPECT_TRUE(r.stopped);
  EXPECT_EQ(calls, 23);
  EXPECT_EQ(r.trials.size(), 22u);  // the 23rd was running when the stop came
  o.budget = 7;
  int seen = 0;
  const SearchResult b =
      cmaes_maximise([](const auto& x) { return neg_sphere(x, 0.5); }, std::vector(3, 0.0), o,
                     [&](const SearchTrial&) { ++seen; });
  EXPECT_EQ(b.trials.size(), 7u);
  EXPECT_EQ(seen, 7);
  EXPECT_FALSE(b.stopped);
  EXPECT_THROW(cmaes_maximise([](const auto&) { return 0.0; }, {}, o), std::invalid_argument);
}

}  // namespace
}  // namespace parkmap
